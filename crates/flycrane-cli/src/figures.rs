//! The pictures `bench` and `fly` write (flycrane-plot's), behind the `plots` feature, on by
//! default. A planner project that wants the tables and files but not the plotting crates
//! depends on `flycrane-cli` with `default-features = false`: then every picture here is
//! `None`, and the tools list what they left out (docs/architecture.md §5).

use flycrane_bench::{Bench, Entry, RangeLimits, Record};
use flycrane_core::flight::{Sample, Stretch};
use flycrane_core::scene::Scene;

/// A picture's PNG bytes; `None` where the program was built without its pictures; the
/// message where drawing failed.
pub type Png = Result<Option<Vec<u8>>, String>;

/// Said once where pictures were left out.
pub const NOT_DRAWN: &str = "no pictures (built without flycrane-cli's `plots` feature)";

#[cfg(feature = "plots")]
fn drawn(png: Result<Vec<u8>, flycrane_plot::PlotError>) -> Png {
    png.map(Some).map_err(|e| e.to_string())
}

/// Scene `s`'s best cost against time, per entry (`convergence_NAME.png`).
pub fn convergence(name: &str, s: usize, entries: &[Entry], records: &[Record]) -> Png {
    #[cfg(feature = "plots")]
    return drawn(flycrane_plot::runs::convergence_png(
        name,
        s,
        entries,
        records,
        (900, 560),
    ));
    #[cfg(not(feature = "plots"))]
    {
        let _ = (name, s, entries, records);
        Ok(None)
    }
}

/// Swept parameter `k`'s figure (`sweep_NAME.png`).
pub fn sweep(bench: &Bench, k: usize, records: &[Record]) -> Png {
    #[cfg(feature = "plots")]
    return drawn(flycrane_plot::sweep::sweep_png(
        bench,
        k,
        records,
        (1100, 520),
    ));
    #[cfg(not(feature = "plots"))]
    {
        let _ = (bench, k, records);
        Ok(None)
    }
}

/// Scene `s`'s Fig. 6: the tension and force ranges along the paths (`fig6_NAME.png`).
pub fn fig6(scene: (&str, RangeLimits), s: usize, entries: &[Entry], records: &[Record]) -> Png {
    #[cfg(feature = "plots")]
    return drawn(flycrane_plot::runs::fig6_png(
        scene,
        s,
        entries,
        records,
        (900, 700),
    ));
    #[cfg(not(feature = "plots"))]
    {
        let _ = (scene, s, entries, records);
        Ok(None)
    }
}

/// A suite's solved share against time, per family (`suite_success.png`).
pub fn suite_success(bench: &Bench, records: &[Record]) -> Png {
    #[cfg(feature = "plots")]
    return drawn(flycrane_plot::suite::success_png(bench, records));
    #[cfg(not(feature = "plots"))]
    {
        let _ = (bench, records);
        Ok(None)
    }
}

/// A suite's path MW per family (`suite_mw.png`).
pub fn suite_mw(bench: &Bench, records: &[Record]) -> Png {
    #[cfg(feature = "plots")]
    return drawn(flycrane_plot::suite::mw_png(bench, records));
    #[cfg(not(feature = "plots"))]
    {
        let _ = (bench, records);
        Ok(None)
    }
}

/// A flight's tensions and thrusts against time (`flight.png`).
pub fn flight(scene: &Scene, samples: &[Sample], binding: &[Stretch]) -> Png {
    #[cfg(feature = "plots")]
    return drawn(flycrane_plot::flight::flight_png(scene, samples, binding));
    #[cfg(not(feature = "plots"))]
    {
        let _ = (scene, samples, binding);
        Ok(None)
    }
}
