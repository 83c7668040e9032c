//! Benchmark of the dynamics: a 3-hour (10 800 s) simulation at Δt = 0.1 s of a 500 m
//! free-hanging 7-inch flexible riser in 300 m of water, 200 elements, resting on the seabed
//! over ≈ 100 m (penalty contact, Coulomb friction) and driven by a harmonic top motion
//! (heave 1.5 m and surge 1 m, 10 s, ramped over 20 s), generalised-α ρ∞ = 0.4, 2 % Rayleigh
//! damping — run through the whole output pipeline (streamed `timeseries.csv`, envelopes,
//! plots). Prints wall time, time per step, Newton iterations per step and the real-time
//! factor; then the time per step for 100 to 800 elements (60 s runs) and its scaling
//! exponent (1 = linear in the number of elements).
//!
//! Run: `cargo bench -p global-solver --bench dynamics` (add `-- --quick` for a 600 s run
//! instead of three hours).

use global_solver::dynamics::{DynamicProblem, StepView};
use global_solver::input::Model;
use global_solver::statics::StaticsOutcome;
use global_solver::writers::ResultFiles;
use global_solver::{Analysis, Observer};
use riser_shared::output::OutputError;
use std::time::Instant;

const LENGTH: f64 = 500.0;
/// Span that leaves ≈ 100 m on the seabed (catenary with a = 145.7 m, 400 m suspended).
const SPAN: f64 = 352.5;

fn riser(elements: usize, duration_s: f64) -> Model {
    let model = serde_json::json!({
        "environment": {"water_depth_m": 300.0,
            "seabed": {"normal_stiffness_n_per_m3": 1.0e5,
                "friction": {"axial_coefficient": 0.5, "lateral_coefficient": 0.7,
                             "mobilisation_distance_m": 0.01}}},
        "line_types": [{"name": "7in", "mass_kg_per_m": 89.4, "outer_diameter_m": 0.2566,
            "inner_diameter_m": 0.1778, "contents_density_kg_per_m3": 800.0,
            "ea_n": 3.49e8, "gj_nm2": 2.46e6, "bending": {"linear": {"ei_nm2": 6.1e4}}}],
        "lines": [{"name": "riser",
            "end_a": {"position_m": [0.0, 0.0, -300.0], "condition": "pinned"},
            "end_b": {"position_m": [SPAN, 0.0, -20.0], "condition": "pinned"},
            "sections": [{"line_type": "7in", "length_m": LENGTH,
                          "segment_length_m": LENGTH / elements as f64}],
            "initial_shape": "catenary"}],
        "stages": [{"name": "weight", "increments": "auto"}],
        "dynamics": {
            "duration_s": duration_s, "time_step_s": 0.1, "ramp_s": 20.0,
            "rayleigh_damping": {"damping_ratio": 0.02, "periods_s": [4.0, 20.0]},
            "end_motions": [{"end": "B", "harmonic": [
                {"dof": "z", "amplitude_m": 1.5, "period_s": 10.0},
                {"dof": "x", "amplitude_m": 1.0, "period_s": 10.0, "phase_deg": 90.0}]}],
            "channels": [
                {"quantity": "effective_tension_n", "arc_length_m": LENGTH},
                {"quantity": "effective_tension_n", "arc_length_m": 150.0},
                {"quantity": "curvature_per_m", "arc_length_m": 110.0},
                {"quantity": "seabed_reaction_n_per_m", "arc_length_m": 100.0},
                {"quantity": "z_m", "arc_length_m": 110.0}],
            "sample_interval_s": 0.5
        }
    });
    let m: Model = serde_json::from_value(model).expect("benchmark model");
    let v = global_solver::input::validate(&m);
    assert!(v.is_empty(), "{:?}", v.as_slice());
    m
}

/// The same riser with the hysteretic law of the seed bending table instead of linear EI
/// (`data/tables/seed-7in.json`, 10 MPa family, interpolated in each element's tension; its
/// slip stiffness 6.1e4 N·m² is the linear EI): same model, same time step.
fn hysteretic_riser(elements: usize, duration_s: f64) -> Model {
    let mut m = riser(elements, duration_s);
    let table =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../data/tables/seed-7in.json");
    m.line_types[0].bending = serde_json::from_value(serde_json::json!({"table": {
        "file": table, "mode": "hysteretic", "internal_pressure_pa": 1.0e7}}))
    .expect("table law");
    m
}

/// The same riser in an irregular sea with a current (the still-water riser has the Morison
/// drag of its own motion only): JONSWAP Hs = 5 m, Tp = 11 s, γ = 3.3, 100 components,
/// travelling towards +x, ramped over 20 s, and a current of 1.0 m/s at the surface to 0.3 m/s
/// at 150 m and below, towards 30°; same top motion, same time step.
fn irregular_sea_riser(elements: usize, duration_s: f64) -> Model {
    let mut m = riser(elements, duration_s);
    m.environment.current = Some(
        serde_json::from_value(serde_json::json!({"profile": [
            {"depth_m": 0.0, "speed_m_per_s": 1.0, "direction_deg": 30.0},
            {"depth_m": 150.0, "speed_m_per_s": 0.3, "direction_deg": 30.0}]}))
        .expect("current"),
    );
    m.environment.waves = Some(
        serde_json::from_value(serde_json::json!({"ramp_s": 20.0, "trains": [
            {"kind": "jonswap", "hs_m": 5.0, "tp_s": 11.0, "gamma": 3.3, "direction_deg": 0.0,
             "components": 100, "seed": 7}]}))
        .expect("waves"),
    );
    let v = global_solver::input::validate(&m);
    assert!(v.is_empty(), "{:?}", v.as_slice());
    m
}

/// (wall s, ms per step, iterations per step, real-time factor, steps).
fn run(elements: usize, duration_s: f64) -> Figures {
    run_model(riser(elements, duration_s), elements)
}

/// What a benchmark run prints (from its `summary.json`).
struct Figures {
    wall_s: f64,
    ms_per_step: f64,
    iterations_per_step: f64,
    /// Evaluations with the iteration matrix (each factorised) and of the residual alone,
    /// per step.
    tangents_per_step: f64,
    /// Of those, refreshed where an element's tangent went stale, and the share of the
    /// elements recomputed per refresh.
    refreshed_per_step: f64,
    refreshed_element_fraction: f64,
    residual_only_per_step: f64,
    real_time_factor: f64,
    steps: u64,
}

impl Figures {
    /// The solver's effort per step, for the printed lines.
    fn effort(&self) -> String {
        let refreshed = if self.refreshed_per_step > 0.0 {
            format!(
                " of which {:.2} refreshed, {:.1} % of the elements each",
                self.refreshed_per_step,
                100.0 * self.refreshed_element_fraction
            )
        } else {
            String::new()
        };
        format!(
            "{:.2} Newton iterations per step ({:.2} evaluations with the tangent{refreshed}, \
             {:.2} residual-only)",
            self.iterations_per_step, self.tangents_per_step, self.residual_only_per_step
        )
    }
}

/// The result files, and the wall time of the statics.
struct Timed {
    files: ResultFiles,
    start: Instant,
    statics_s: f64,
}

impl Observer for Timed {
    fn on_statics(&mut self, a: &Analysis, st: &StaticsOutcome) -> Result<(), OutputError> {
        self.statics_s = self.start.elapsed().as_secs_f64();
        self.files.on_statics(a, st)
    }
    fn on_dynamics_start(
        &mut self,
        a: &Analysis,
        d: &global_solver::input::Dynamics,
        st: &StaticsOutcome,
        settings: &global_solver::dynamics::LoopSettings,
    ) -> Result<(), OutputError> {
        self.files.on_dynamics_start(a, d, st, settings)
    }
    fn on_step(&mut self, p: &DynamicProblem<'_>, v: &StepView<'_>) -> Result<(), OutputError> {
        self.files.on_step(p, v)
    }
}

fn run_model(model: Model, elements: usize) -> Figures {
    let analysis =
        global_solver::resolve(model, std::path::Path::new("")).expect("benchmark model");
    let dir = tempfile::tempdir().expect("temporary directory");
    let mut timed = Timed {
        files: ResultFiles::new(dir.path()),
        start: Instant::now(),
        statics_s: 0.0,
    };
    let outcome = global_solver::run(&analysis, &mut timed).expect("outputs written");
    assert!(outcome.statics.converged(), "{:?}", outcome.statics.failure);
    let statics_s = timed.statics_s;
    let summary = timed
        .files
        .finish(&analysis, &outcome)
        .expect("outputs written");
    let s = summary.dynamics.expect("a dynamic run");
    assert!(s.failure.is_none(), "{:?}", s.failure);
    let touching = s
        .max_seabed_reaction_n_per_m
        .map(|e| e.value)
        .unwrap_or(0.0);
    eprintln!(
        "  {elements} elements: statics {statics_s:.2} s; max top tension {:.0} N; max seabed \
         reaction {touching:.0} N/m",
        s.max_effective_tension_n
            .map(|e| e.value)
            .unwrap_or(f64::NAN)
    );
    Figures {
        wall_s: s.wall_time_s,
        ms_per_step: s.wall_time_per_step_ms,
        iterations_per_step: s.newton_iterations_per_step,
        tangents_per_step: s.tangent_evaluations_per_step,
        refreshed_per_step: s.refreshed_tangent_evaluations_per_step,
        refreshed_element_fraction: s.refreshed_element_fraction,
        residual_only_per_step: s.residual_only_evaluations_per_step,
        real_time_factor: s.real_time_factor,
        steps: s.steps,
    }
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let duration = if quick { 600.0 } else { 10_800.0 };
    println!("3-hour riser benchmark ({duration} s simulated, Δt = 0.1 s, 200 elements):");
    let linear = run(200, duration);
    println!(
        "  steps {}, wall {:.2} s, {:.3} ms per step, {}, {:.0}× real time",
        linear.steps,
        linear.wall_s,
        linear.ms_per_step,
        linear.effort(),
        linear.real_time_factor
    );
    let h = run_model(hysteretic_riser(200, duration), 200);
    println!(
        "  hysteretic bending (seed table, 10 MPa; same model and Δt): wall {:.2} s, {:.3} ms \
         per step ({:.2}× linear), {}, {:.0}× real time",
        h.wall_s,
        h.ms_per_step,
        h.ms_per_step / linear.ms_per_step,
        h.effort(),
        h.real_time_factor
    );
    let w = run_model(irregular_sea_riser(200, duration), 200);
    println!(
        "  irregular sea + current (JONSWAP Hs 5 m, Tp 11 s, 100 components; current 1.0 → \
         0.3 m/s; same model and Δt): wall {:.2} s, {:.3} ms per step ({:.2}× still water), \
         {}, {:.0}× real time",
        w.wall_s,
        w.ms_per_step,
        w.ms_per_step / linear.ms_per_step,
        w.effort(),
        w.real_time_factor
    );
    println!("time per step against the number of elements (60 s runs):");
    println!("  elements  ms_per_step  iterations_per_step  ms_per_iteration");
    let mut points = Vec::new();
    for n in [100usize, 200, 400, 800] {
        let f = run(n, 60.0);
        let (ms, it) = (f.ms_per_step, f.iterations_per_step);
        println!("  {n:>8}  {ms:>11.3}  {it:>19.2}  {:>16.3}", ms / it);
        points.push((n as f64, ms / it));
    }
    let (a, b) = (points[0], points[points.len() - 1]);
    println!(
        "scaling exponent of the time per iteration (100 → 800 elements): {:.3}",
        (b.1 / a.1).ln() / (b.0 / a.0).ln()
    );
}
