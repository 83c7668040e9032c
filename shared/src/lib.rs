//! Common pieces of the riser toolkit, used by both `section-tool` and `global-solver`.
//!
//! - [`bending_table`]: the `riser-bending-table/1` file that passes a pipe's bending law from
//!   the cross-section analysis to the global analysis, with validation on load.
//! - [`hysteresis`]: the Masing / Iwan hysteretic bending law built from a backbone.
//! - [`input`]: reading JSON input with errors that name the file, the JSON path and the rule;
//!   one document per file, size cap, regular files only.
//! - [`output`]: writing result files whole or not at all (unhijackable temporary files).
//! - [`run_dir`]: a run owns its output directory (check up front, lock, staging, swap in on
//!   commit); [`run_status`]: how a run ended; [`provenance`]: tool, version, input SHA-256.
//! - [`interrupt`]: SIGINT/SIGTERM stop a run at the end of a step.
//! - [`limits`]: a budget of elements, steps, memory and output volume, checked up front.
//! - [`plot_level`]: `--plots none|summary|all`.
//! - [`time_grid`]: t = n·Δt without drift, ending exactly at the duration.
//! - [`plotting`]: the plotting setup (embedded DejaVu Sans font, common chart style).
//! - [`simd`]: the hot kernels' run-time dispatch to an AVX2 build (same bits as baseline).
//! - [`vtk`]: ParaView output (`.vtp` PolyData, `.pvd` collection).
//! - [`warnings`]: counted warnings for `summary.json` (e.g. a table clamped), never silent.
//! - [`units`]: physical constants and unit conversions (SI everywhere).
//! - [`wire_stress_table`]: the `riser-wire-stress-table/1` file: armour wire stresses per load
//!   case, from `section-tool` to the fatigue analysis.
//!
//! # A run, from a binary's point of view
//!
//! Everything that can refuse the run happens before solving (exit 2); the results go to a
//! staging directory and are committed with the run's status whatever happens after.
//!
//! ```no_run
//! use riser_shared::{limits, Budget, Demand, Interrupt, RunDirectory, RunProvenance, RunStatus};
//! # fn solve_step(_: usize) -> bool { true }
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! # let (input, out, force) = (std::path::Path::new("m.json"), std::path::Path::new("out"), false);
//! let stop = Interrupt::install()?;                                  // once, first thing
//! let prov = RunProvenance::new("global-solver", env!("CARGO_PKG_VERSION"), Some(input))?;
//! let steps = limits::step_count(600.0, 0.01).unwrap();
//! Budget::default().check(&Demand { elements: 400, steps, memory_bytes: 0,
//!     output_bytes: limits::csv_bytes(steps, 12) })?;                   // Err -> exit 2
//! let run = RunDirectory::open(out, prov, force)?;                    // Err -> exit 2
//! let mut ts = riser_shared::output::StreamingFile::create(&run.path("timeseries.csv"))?;
//! let mut status = RunStatus::Converged;
//! for n in 0..steps as usize {
//!     if !solve_step(n) { status = RunStatus::NotConverged; break; }
//!     writeln!(ts.writer(), "{}", n as f64 * 0.01)?;
//!     if stop.requested() { status = RunStatus::Interrupted; break; } // end of the step
//! }
//! if ts.finish().is_err() { status = RunStatus::FailedToWrite; }     // summary.json too
//! run.commit(status)?;
//! if status == RunStatus::Interrupted { std::process::exit(stop.exit_code()); }
//! # Ok(()) }
//! ```

pub mod bending_table;
pub mod hysteresis;
pub mod input;
pub mod interrupt;
pub mod limits;
pub mod output;
pub mod plot_level;
pub mod plotting;
pub mod provenance;
pub mod run_dir;
pub mod run_status;
pub mod simd;
pub mod time_grid;
pub mod units;
pub mod vtk;
pub mod warnings;
pub mod wire_stress_table;

pub use interrupt::Interrupt;
pub use limits::{Budget, Demand};
pub use plot_level::PlotLevel;
pub use provenance::RunProvenance;
pub use run_dir::{RunDirError, RunDirectory};
pub use run_status::RunStatus;

#[cfg(test)]
mod test_support;
