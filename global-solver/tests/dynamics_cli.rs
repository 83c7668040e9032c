//! The command line with a `dynamics` block: `run` writes timeseries.csv, envelope.csv, the
//! plots and the summary's dynamics block (exit 0); a time step that cannot converge stops
//! the run with exit 1 and everything up to it written; `check` names the JSON path (or the
//! time-series file) of every broken rule (exit 2).

use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_global-solver"))
}

fn write(dir: &Path, v: &Value) -> PathBuf {
    let p = dir.join("model.json");
    std::fs::write(&p, serde_json::to_string_pretty(v).unwrap()).unwrap();
    p
}

fn read_csv(p: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(p).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

/// A 20 m hanging line (20 elements) clamped at the top, in air, with a top heave motion.
fn hanging(dynamics: Value) -> Value {
    json!({
        "environment": {"water_density_kg_per_m3": 0.0},
        "line_types": [{"name": "rope", "mass_kg_per_m": 5.0, "outer_diameter_m": 0.05,
            "ea_n": 1e7, "gj_nm2": 1e3, "bending": {"linear": {"ei_nm2": 100.0}}}],
        "lines": [{"name": "rope",
            "end_a": {"position_m": [0.0, 0.0, -20.0], "condition": "free"},
            "end_b": {"position_m": [0.0, 0.0, 0.0], "condition": "fixed"},
            "sections": [{"line_type": "rope", "length_m": 20.0, "segment_length_m": 1.0}]}],
        "stages": [{"name": "hang", "increments": 2}],
        "dynamics": dynamics
    })
}

/// `global-solver run -q --plots <plots>` of the shipped model `data/models/<name>` into `out`.
fn run_shipped(name: &str, plots: &str, out: &Path) -> std::process::Output {
    let model = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../data/models")
        .join(name);
    bin()
        .args(["run", "-q", "--plots", plots])
        .arg(&model)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

#[test]
fn run_writes_time_histories_envelopes_plots_and_summary() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_shipped("cantilever-pluck.json", "all", dir.path());
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        out.stderr.is_empty(),
        "--quiet prints nothing: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (header, rows) = read_csv(&dir.path().join("timeseries.csv"));
    assert_eq!(header[0], "time_s");
    assert_eq!(header[1], "z_m@20");
    assert_eq!(header[4], "bending_moment_y_nm@0");
    assert_eq!(rows.len(), 1001, "t = 0 and 1000 steps");
    assert!((rows[1000][0] - 10.0).abs() < 1e-9);
    let (eh, erows) = read_csv(&dir.path().join("envelope.csv"));
    assert_eq!(
        &eh[..10],
        [
            "node",
            "arc_length_m",
            "min_effective_tension_n",
            "max_effective_tension_n",
            "min_bending_moment_nm",
            "max_bending_moment_nm",
            "min_curvature_per_m",
            "max_curvature_per_m",
            "min_z_m",
            "max_z_m"
        ]
    );
    assert_eq!(erows.len(), 41);
    // The envelope at the tip spans exactly the sampled tip history (sampled every step).
    let z: Vec<f64> = rows.iter().map(|r| r[1]).collect();
    let zmin = z.iter().cloned().fold(f64::INFINITY, f64::min);
    let zmax = z.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(erows[40][8], zmin);
    assert_eq!(erows[40][9], zmax);
    for f in [
        "timeseries_z_m_at_20.png",
        "envelope_tension.png",
        "envelope_bending_moment.png",
        "envelope_curvature.png",
        "envelope_z.png",
        "moment_curvature_at_0.png",
        "static.csv",
    ] {
        assert!(dir.path().join(f).exists(), "{f}");
    }
    let s: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(s["converged"], true);
    let d = &s["dynamics"];
    assert_eq!(d["converged"], true);
    assert_eq!(d["steps"], 1000);
    assert!((d["simulated_time_s"].as_f64().unwrap() - 10.0).abs() < 1e-9);
    assert!(d["wall_time_s"].as_f64().unwrap() > 0.0);
    assert!(d["newton_iterations"].as_u64().unwrap() >= 1000);
    // The solver's effort: every (sub)step's solve starts with an evaluation with its
    // tangent, and every Newton iteration evaluates one new iterate; the start state is
    // evaluated once more, without its tangent.
    let per_step = |k: &str| d[k].as_f64().unwrap_or_else(|| panic!("{k}")) * 1000.0;
    let (tangents, residual_only) = (
        per_step("tangent_evaluations_per_step").round(),
        per_step("residual_only_evaluations_per_step").round(),
    );
    let substeps = d["substeps"].as_f64().unwrap();
    let iterations = d["newton_iterations"].as_f64().unwrap();
    assert!(
        tangents >= substeps,
        "{tangents} tangents, {substeps} substeps"
    );
    assert!(residual_only >= 1.0, "the start state's evaluation");
    // A linear bending law: no iteration matrix refreshed element by element.
    assert_eq!(d["refreshed_tangent_evaluations_per_step"], 0.0);
    assert_eq!(d["refreshed_element_fraction"], 0.0);
    assert!(
        tangents + residual_only >= 1.0 + substeps + iterations,
        "{tangents} + {residual_only} evaluations, {substeps} substeps, {iterations} iterations"
    );
    let m = &d["max_bending_moment_nm"];
    assert_eq!(m["arc_length_m"], 0.0, "largest moment at the root");
    let max_m = erows.iter().map(|r| r[5]).fold(0.0, f64::max);
    assert_eq!(m["value"].as_f64().unwrap(), max_m);
    for k in [
        "max_effective_tension_n",
        "min_effective_tension_n",
        "max_curvature_per_m",
    ] {
        assert!(
            d[k]["arc_length_m"].is_number() && d[k]["time_s"].is_number(),
            "{k}"
        );
    }
}

#[test]
fn prescribed_heave_is_the_envelope_of_the_moved_end() {
    let dir = tempfile::tempdir().unwrap();
    let m = hanging(
        json!({"duration_s": 4.0, "time_step_s": 0.05, "scheme": "newmark",
        "end_motions": [{"end": "B", "harmonic": [{"dof": "z", "amplitude_m": 0.5, "period_s": 2.0}]}]}),
    );
    let p = write(dir.path(), &m);
    let o = dir.path().join("out");
    let out = bin()
        .args(["run", "-q"])
        .arg(&p)
        .arg("--out")
        .arg(&o)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (header, rows) = read_csv(&o.join("timeseries.csv"));
    // Default channels: tension at both ends and the position of end B.
    assert_eq!(
        header,
        [
            "time_s",
            "effective_tension_n@0",
            "effective_tension_n@20",
            "x_m@20",
            "y_m@20",
            "z_m@20"
        ]
    );
    for r in &rows {
        let expected = 0.5 * (std::f64::consts::PI * r[0]).sin();
        assert!(
            (r[5] - expected).abs() < 1e-12,
            "t {}: {} vs {expected}",
            r[0],
            r[5]
        );
    }
    let (_, env) = read_csv(&o.join("envelope.csv"));
    let top = env.last().unwrap();
    assert!(
        (top[8] + 0.5).abs() < 1e-12 && (top[9] - 0.5).abs() < 1e-12,
        "{top:?}"
    );
}

#[test]
fn a_step_that_cannot_converge_stops_with_exit_1_and_keeps_the_results() {
    let dir = tempfile::tempdir().unwrap();
    // Still for 1 s, then the top is snatched 5 m down in 0.05 s; two Newton iterations
    // and one subdivision allowed.
    std::fs::write(
        dir.path().join("snatch.csv"),
        "time_s,z_m\n0,0\n1,0\n1.05,-5\n3,-5\n",
    )
    .unwrap();
    let m = hanging(
        json!({"duration_s": 2.0, "time_step_s": 0.05, "max_subdivisions": 1,
        "solver": {"max_iterations": 2},
        "end_motions": [{"end": "B", "time_series": {"file": "snatch.csv", "interpolation": "linear"}}]}),
    );
    let p = write(dir.path(), &m);
    let o = dir.path().join("out");
    let out = bin()
        .arg("run")
        .arg(&p)
        .arg("--out")
        .arg(&o)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("dynamics did not converge")
            && err.contains("did not converge, even subdivided"),
        "{err}"
    );
    let s: Value =
        serde_json::from_str(&std::fs::read_to_string(o.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["converged"], false);
    let d = &s["dynamics"];
    assert_eq!(d["converged"], false);
    let f = &d["failure"];
    let t_fail = f["time_s"].as_f64().unwrap();
    assert!((0.9..1.2).contains(&t_fail), "{f}");
    assert!(f["message"].as_str().unwrap().contains("s to"), "{f}");
    assert!(f["hint"].as_str().unwrap().contains("results up to"), "{f}");
    let (_, rows) = read_csv(&o.join("timeseries.csv"));
    let last = rows.last().unwrap()[0];
    assert!(
        last <= t_fail + 1e-9 && last > t_fail - 0.05 - 1e-9,
        "last row {last}, failure {t_fail}"
    );
    assert!(o.join("envelope.csv").exists());
}

#[test]
fn check_reports_every_broken_dynamics_rule_with_its_path() {
    let dir = tempfile::tempdir().unwrap();
    let mut m = hanging(
        json!({"duration_s": 2.0, "time_step_s": 0.05, "scheme": "newmark",
        "rho_infinity": 0.5, "sample_interval_s": 0.07,
        "point_load_factors": {"nope": 0.0},
        "end_motions": [{"end": "A", "harmonic": [{"dof": "z", "amplitude_m": 1.0, "period_s": 2.0, "phase_deg": 30.0}]}],
        "channels": [{"quantity": "z_m", "arc_length_m": 25.0}]}),
    );
    let p = write(dir.path(), &m);
    let out = bin().arg("check").arg(&p).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    for needle in [
        "dynamics.rho_infinity: applies to \"scheme\": \"generalised_alpha\" only",
        "dynamics.sample_interval_s = 0.07: must be a whole multiple of time_step_s",
        "dynamics.point_load_factors.nope: unknown point load",
        "dynamics.end_motions[0].end: end A is free",
        "dynamics.end_motions[0].harmonic[0].phase_deg",
        "dynamics.channels[0].arc_length_m = 25: must be in [0, 20]",
    ] {
        assert!(err.contains(needle), "missing «{needle}» in\n{err}");
    }
    // A missing time-series file names the file.
    m["dynamics"] = json!({"duration_s": 2.0, "time_step_s": 0.05,
        "end_motions": [{"end": "B", "time_series": {"file": "missing.csv"}}]});
    let p = write(dir.path(), &m);
    let out = bin().arg("check").arg(&p).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("missing.csv: cannot read"), "{err}");
    // The schema documents the block.
    let out = bin().arg("schema").output().unwrap();
    let schema = String::from_utf8_lossy(&out.stdout);
    assert!(
        schema.contains("time_step_s")
            && schema.contains("rho_infinity")
            && schema.contains("moment_curvature_loops")
    );
}

#[test]
fn envelope_and_extremes_cover_the_statistics_window_only() {
    let dir = tempfile::tempdir().unwrap();
    // Heave 0.5·sin(πt) without ramp over [0, 1.4] s; the window [0.6, 1.4] s excludes the
    // crest at t = 0.5 s: the top's z range is ±0.5·sin(0.6π) (at t = 0.6 and 1.4 s).
    let m = hanging(
        json!({"duration_s": 1.4, "time_step_s": 0.05, "scheme": "newmark",
        "statistics_from_s": 0.6,
        "end_motions": [{"end": "B", "harmonic": [{"dof": "z", "amplitude_m": 0.5, "period_s": 2.0}]}]}),
    );
    let p = write(dir.path(), &m);
    let out = bin()
        .args(["run", "-q", "--force"])
        .arg(&p)
        .arg("--out")
        .arg(dir.path())
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (_, env) = read_csv(&dir.path().join("envelope.csv"));
    let top = env.last().unwrap();
    let edge = 0.5 * (0.6 * std::f64::consts::PI).sin();
    println!(
        "window envelope of the top z: {} .. {} (whole run ±0.5)",
        top[8], top[9]
    );
    assert!(
        (top[8] + edge).abs() < 1e-9 && (top[9] - edge).abs() < 1e-9,
        "{top:?}"
    );
    let s: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(s["dynamics"]["statistics_from_s"], json!(0.6));
    let t = s["dynamics"]["max_effective_tension_n"]["time_s"]
        .as_f64()
        .unwrap();
    assert!(t >= 0.6 - 1e-9, "extreme at {t} s, before the window");
    // A window that starts at or after the end of the run is refused with its path.
    let bad = hanging(json!({"duration_s": 1.4, "time_step_s": 0.05, "statistics_from_s": 1.4}));
    let p = write(dir.path(), &bad);
    let out = bin().arg("check").arg(&p).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("dynamics.statistics_from_s"));
}

/// The hysteretic `pure-vibration` example refreshes its later iteration matrices of a step
/// where an element's tangent went stale (README, "Dynamics"): some of the evaluations with
/// the tangent are refreshed ones, each recomputing a share of the elements in (0, 1).
#[test]
fn hysteretic_run_refreshes_its_iteration_matrices() {
    let dir = tempfile::tempdir().unwrap();
    let out = run_shipped("pure-vibration.json", "none", dir.path());
    assert_eq!(out.status.code(), Some(0));
    let s: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap())
            .unwrap();
    let d = &s["dynamics"];
    assert_eq!(d["converged"], true);
    let num = |k: &str| d[k].as_f64().unwrap_or_else(|| panic!("{k}"));
    let (tangents, refreshed) = (
        num("tangent_evaluations_per_step"),
        num("refreshed_tangent_evaluations_per_step"),
    );
    assert!(
        refreshed > 0.0 && refreshed < tangents,
        "{refreshed} of {tangents}"
    );
    assert!(
        tangents - refreshed >= 1.0,
        "a full tangent per step at least"
    );
    let fraction = num("refreshed_element_fraction");
    assert!(fraction > 0.0 && fraction < 1.0, "{fraction}");
}
