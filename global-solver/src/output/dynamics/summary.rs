//! The `dynamics` block of `summary.json` ([`DynamicsSummary`]): closing the recording of a
//! run ([`finish_dynamics`]), its statistics, extremes and files, and where and why it
//! stopped ([`DynamicsFailureSummary`]).

use super::recorder::DynamicsRecorder;
use crate::app::DynamicsOutcome;
use crate::input::dynamics::Dynamics;
use crate::output::vtk::VTK_DIR;
use crate::post::envelope::TimedExtreme;
use crate::post::touchdown::TouchdownRange;
use crate::solve::dynamics::{DynamicsFailure, Scheme};
use riser_shared::output::OutputError;
use serde::Serialize;
use std::path::Path;

/// Where and why the dynamics stopped (summary.json).
#[derive(Debug, Clone, Serialize)]
pub struct DynamicsFailureSummary {
    /// Time of the last row of `timeseries.csv`: the results written go up to it, s
    /// (`null`: no row was written).
    pub time_s: Option<f64>,
    /// Last converged state (a substep inside the failing step when it was subdivided; not
    /// written, as output is at whole steps), s.
    pub reached_time_s: f64,
    /// End of the time step that failed, s.
    pub attempted_time_s: f64,
    pub smallest_step_s: f64,
    pub subdivisions: u32,
    pub residual_n: Option<f64>,
    pub message: String,
    pub hint: String,
}

/// The `dynamics` block of `summary.json`.
#[derive(Debug, Clone, Serialize)]
pub struct DynamicsSummary {
    pub converged: bool,
    /// `newmark` or `generalised_alpha`.
    pub scheme: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rho_infinity: Option<f64>,
    pub time_step_s: f64,
    pub duration_s: f64,
    /// Nominal steps completed.
    pub steps: u64,
    /// Converged substeps (more than `steps` when steps were subdivided).
    pub substeps: u64,
    pub subdivided_steps: u64,
    pub simulated_time_s: f64,
    /// Wall time of the time integration (including the streamed time series), s.
    pub wall_time_s: f64,
    pub newton_iterations: u64,
    pub newton_iterations_per_step: f64,
    /// Evaluations of the step equations with their iteration matrix (each followed by a
    /// factorisation), per nominal step; every evaluation counted, the failed attempts'
    /// too.
    pub tangent_evaluations_per_step: f64,
    /// Of those, the evaluations whose iteration matrix was the step's first refreshed where
    /// an element's tangent went stale (hysteretic section laws; README, "Dynamics"), per
    /// nominal step.
    pub refreshed_tangent_evaluations_per_step: f64,
    /// The share of the line's elements whose tangent a refreshed evaluation recomputed, on
    /// average (0 without refreshed evaluations).
    pub refreshed_element_fraction: f64,
    /// Evaluations of the residual alone (the probes, the chord steps' iterates, the
    /// converged iterates' checks, the line searches), per nominal step.
    pub residual_only_evaluations_per_step: f64,
    pub wall_time_per_step_ms: f64,
    /// Simulated time / wall time.
    pub real_time_factor: f64,
    /// Start of the window of the envelopes and extremes, s (`dynamics.statistics_from_s`).
    pub statistics_from_s: f64,
    pub max_effective_tension_n: Option<TimedExtreme>,
    pub min_effective_tension_n: Option<TimedExtreme>,
    pub max_bending_moment_nm: Option<TimedExtreme>,
    pub max_curvature_per_m: Option<TimedExtreme>,
    pub max_seabed_reaction_n_per_m: Option<TimedExtreme>,
    /// Range of the touchdown point (the `touchdown_arc_length_m` channel: the first contact
    /// from the hang-off end) over the statistics window; absent without a seabed or when
    /// the line never touched down in the window.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub touchdown: Option<TouchdownRange>,
    /// The bend stiffener's envelope over the run (lines with one).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bend_stiffener: Option<crate::post::stiffener::StiffenerEnvelope>,
    /// Files written into the output directory.
    pub files: Vec<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failure: Option<DynamicsFailureSummary>,
    /// Time of the last row of `timeseries.csv`, s (`null`: none written).
    pub results_written_to_s: Option<f64>,
    /// ParaView frames written (`vtk/dynamics_<step>.vtp`, listed in `vtk/dynamics.pvd`).
    pub vtk_frames: usize,
    /// Energy bookkeeping over the run ([`crate::solve::dynamics::energy::EnergyBalance`]).
    pub energy: crate::solve::dynamics::energy::EnergySummary,
}

fn failure_summary(
    f: &DynamicsFailure,
    scheme: Scheme,
    written_to_s: Option<f64>,
) -> DynamicsFailureSummary {
    let scheme_hint = if matches!(scheme, Scheme::Newmark { gamma, .. } if gamma <= 0.5) {
        "; Newmark average acceleration does not damp the unresolved stiff (axial) modes, \
         which large-rotation motion can pump up: use \"scheme\": \"generalised_alpha\" \
         (rho_infinity < 1)"
    } else {
        ""
    };
    let written = written_to_s.map_or_else(
        || "no time step was written".to_string(),
        |t| format!("results up to t = {t} s are written"),
    );
    DynamicsFailureSummary {
        time_s: written_to_s,
        reached_time_s: f.time_s,
        attempted_time_s: f.attempted_time_s,
        smallest_step_s: f.smallest_step_s,
        subdivisions: f.subdivisions,
        residual_n: f.residual_n(),
        message: f.to_string(),
        hint: format!(
            "{written}; reduce dynamics.time_step_s or allow more \
             dynamics.max_subdivisions, check that the end motions and loads are physical \
             (amplitudes, periods), or add Rayleigh damping{scheme_hint}"
        ),
    }
}

/// Close the recording of a dynamic run (`timeseries.csv`, and with at least one sample
/// `envelope.csv` and the plots) and return the `dynamics` block of `summary.json`.
pub fn finish_dynamics(
    dir: &Path,
    d: &Dynamics,
    outcome: &DynamicsOutcome,
    recorder: DynamicsRecorder,
) -> Result<DynamicsSummary, OutputError> {
    let stats = &outcome.statistics;
    let wall = outcome.wall_time_s;
    let e = recorder.envelope.clone();
    let plots = recorder.plots;
    let mut channels = recorder.channel_plot_files();
    if !plots.all() {
        channels.clear();
    }
    let written_to_s = recorder.last_row_time_s();
    // The frames themselves are listed in the collection.
    let vtk_files: Vec<String> = recorder
        .vtk
        .iter()
        .map(|_| format!("{VTK_DIR}/dynamics.pvd"))
        .collect();
    let vtk_frames = recorder.vtk_frames();
    let loop_files = recorder.loop_plot_files();
    let stiffener = recorder.stiffener.clone();
    let energy = recorder.energy.summary(outcome.scheme);
    let touchdown = recorder.touchdown.as_ref().and_then(|t| t.1);
    recorder.finish(dir)?;
    let mut files: Vec<String> = vec!["timeseries.csv".into()];
    if let Some(s) = stiffener.as_ref().filter(|_| e.samples > 0) {
        files.push(crate::output::stiffener_plots::write_envelope_plot(dir, s)?);
    }
    if e.samples > 0 {
        files.push("envelope.csv".into());
        files.extend(channels);
        if plots.summary() {
            files.extend(DynamicsRecorder::envelope_plot_files());
            files.extend(loop_files);
        }
    }
    files.extend(vtk_files);
    let steps = stats.steps.max(1) as f64;
    let ev = &stats.evaluations;
    let (name, rho) = match outcome.scheme {
        Scheme::Newmark { .. } => ("newmark", None),
        Scheme::GeneralisedAlpha { rho_infinity } => ("generalised_alpha", Some(rho_infinity)),
    };
    Ok(DynamicsSummary {
        converged: outcome.failure.is_none() && outcome.interrupted_at_s.is_none(),
        vtk_frames,
        scheme: name.into(),
        rho_infinity: rho,
        time_step_s: d.time_step_s,
        duration_s: d.duration_s,
        steps: stats.steps,
        substeps: stats.substeps,
        subdivided_steps: stats.subdivided_steps,
        simulated_time_s: stats.simulated_time_s,
        wall_time_s: wall,
        newton_iterations: stats.newton_iterations,
        newton_iterations_per_step: stats.newton_iterations as f64 / steps,
        tangent_evaluations_per_step: (ev.with_tangent + ev.with_refreshed_tangent) as f64 / steps,
        refreshed_tangent_evaluations_per_step: ev.with_refreshed_tangent as f64 / steps,
        refreshed_element_fraction: ev.refreshed_element_fraction(),
        residual_only_evaluations_per_step: ev.residual_only as f64 / steps,
        wall_time_per_step_ms: 1e3 * wall / steps,
        real_time_factor: if wall > 0.0 {
            stats.simulated_time_s / wall
        } else {
            0.0
        },
        statistics_from_s: d.statistics_start_s(),
        max_effective_tension_n: e.max_effective_tension_n,
        min_effective_tension_n: e.min_effective_tension_n,
        max_bending_moment_nm: e.max_bending_moment_nm,
        max_curvature_per_m: e.max_curvature_per_m,
        max_seabed_reaction_n_per_m: e.max_seabed_reaction_n_per_m,
        touchdown,
        bend_stiffener: stiffener,
        files,
        failure: outcome
            .failure
            .as_ref()
            .map(|f| failure_summary(f, outcome.scheme, written_to_s)),
        results_written_to_s: written_to_s,
        energy,
    })
}
