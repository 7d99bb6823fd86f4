//! `mcone plot validation`: the 2000-push experiment of `mcone validate`
//! (the paper's Fig. 10, DESIGN §6.3) as a scatter in a plane of twist
//! space: each push green when the exact stick test says it sticks, red
//! when it slips, filled when the polyhedral cone contains it and a ring
//! when not, with the four counts. The pushes and verdicts are the core's
//! (`experiment::classify`), the same the viewer's validation window draws.

use super::{Figure, Mark};
use crate::Invalid;
use crate::args::{PlotValidationArgs, ScatterPlane};
use crate::output::{Setup, pusher_index};
use motioncone_core::experiment::{ClassifiedPush, Table, classify};
use motioncone_core::units::show_number;
use plotters::coord::Shift;
use plotters::prelude::*;

/// A push that sticks by the exact test (the viewer's colour).
const STICKS: RGBColor = RGBColor(20, 120, 50);
/// A push that slips.
const SLIPS: RGBColor = RGBColor(200, 35, 35);

/// The figure.
pub struct Scatter {
    title: String,
    /// `(across, up)` indices into `[Vx, Vz, ω]` and their names.
    axes: (usize, usize),
    pushes: Vec<ClassifiedPush>,
    table: Table,
}

/// Axis names with units, indexed like `[Vx, Vz, ω]`.
const AXES: [&str; 3] = ["Vx [mm/s]", "Vz [mm/s]", "ω [deg/s]"];

impl Scatter {
    /// Classify the pushes `a` asks for.
    pub fn new(a: &PlotValidationArgs) -> Result<Self, Invalid> {
        if a.pushes == 0 || a.pushes > 1_000_000 {
            return Err(Invalid(format!(
                "--pushes: {} is out of range [1, 1000000]",
                a.pushes
            )));
        }
        let mut s = Setup::new(&a.common)?;
        let index = pusher_index(&s.scenario, a.pusher.as_deref())?;
        // The experiment starts from the requested pose, as `mcone validate`.
        s.scenario.task.start = s.pose;
        let pushes = classify(&s.scenario, index, s.grip, a.pushes, a.seed, None)
            .map_err(|e| Invalid(format!("--grip: {e}")))?;
        let axes = match a.plane {
            ScatterPlane::VxVz => (0, 1),
            ScatterPlane::VxW => (0, 2),
            ScatterPlane::VzW => (1, 2),
        };
        Ok(Self {
            title: format!(
                "{}: {} pushes against {} at {} N, seed {}",
                s.scenario.object.name,
                a.pushes,
                s.scenario.pushers[index].name,
                show_number(s.grip),
                a.seed
            ),
            axes,
            table: Table::of(&pushes),
            pushes,
        })
    }

    /// A push's coordinates in the plane drawn.
    fn at(&self, p: &ClassifiedPush) -> (f64, f64) {
        let v = p.twist.to_mm_deg();
        (v[self.axes.0], v[self.axes.1])
    }
}

impl Figure for Scatter {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        let mut chart = super::chart(
            root,
            &self.title,
            self.axes(),
            (AXES[self.axes.0], AXES[self.axes.1]),
        )?;
        let t = &self.table;
        let classes = [
            (
                true,
                true,
                t.inside_stick,
                "stick (exact), in the polyhedral cone",
            ),
            (true, false, t.outside_stick, "stick, outside the polyhedral cone"),
            (false, true, t.inside_slip, "slip (exact), in the polyhedral cone"),
            (false, false, t.outside_slip, "slip, outside the polyhedral cone"),
        ];
        let mut items = Vec::new();
        for (stick, inside, count, what) in classes {
            let c = if stick { STICKS } else { SLIPS };
            let style = if inside { c.filled() } else { c.stroke_width(1) };
            chart
                .draw_series(
                    self.pushes
                        .iter()
                        .filter(|p| p.sticks == stick && p.inside == inside)
                        .map(|p| Circle::new(self.at(p), 3, style)),
                )
                .map_err(e)?;
            let mark = if inside { Mark::Dot(c) } else { Mark::Ring(c) };
            items.push((mark, format!("{count} {what}")));
        }
        super::legend(root, &items)?;
        Ok(())
    }

    fn axes(&self) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
        let span = |k: usize| {
            let (lo, hi) = self
                .pushes
                .iter()
                .map(|p| self.at(p))
                .fold((0.0f64, 0.0f64), |(lo, hi), q| {
                    let x = if k == 0 { q.0 } else { q.1 };
                    (lo.min(x), hi.max(x))
                });
            let pad = 0.05 * (hi - lo).max(1e-9);
            (lo - pad)..(hi + pad)
        };
        (span(0), span(1))
    }

    fn shows(&self) -> String {
        let t = &self.table;
        format!(
            "validation scatter: {} pushes, {} where the polyhedral cone and the exact test disagree",
            t.total(),
            t.disagreements()
        )
    }
}
