//! `mcone plot cone`: every pusher's exact motion cone (DESIGN §3.4) cut by
//! the plane of one ω, as the (Vx, Vz) twists that stick, and the boundary
//! of the paper's polyhedral cone (§3.5) in the same plane. A twist's
//! verdict depends on its direction only, so at ω = 0 each cut is a union
//! of wedges from the origin; at another ω it is the cone's cross-section.
//! The plane is sampled on a grid of cells with the core's stick test and
//! cone membership; the figure fills each cell by the pushers that stick
//! there.

use super::{Figure, Mark, colour};
use crate::Invalid;
use crate::args::PlotConeArgs;
use crate::output::{Setup, fmt_force, on_table, table_sentence, table_slips};
use motioncone_core::units::{range_refusal, round_to, show_number};
use motioncone_core::{MotionCone, Twist, sticks};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Cells across the sampled rectangle (its rows follow from the plot's
/// aspect).
const CELLS: usize = 240;

/// One horizontal run of cells where the same pushers stick.
struct Run {
    /// Row (0 at the top) and the first and last-but-one column.
    row: usize,
    from: usize,
    to: usize,
    /// Which pushers stick, one bit each.
    mask: u32,
}

/// The figure.
pub struct ConeSlice {
    title: String,
    names: Vec<String>,
    /// The rectangle drawn and sampled (mm/s), and its rows of cells.
    x: std::ops::Range<f64>,
    z: std::ops::Range<f64>,
    runs: Vec<Run>,
    /// Per pusher, the cell corners where its polyhedral cone's membership
    /// changes (mm/s), or `None` when it has no polyhedral cone here.
    boundaries: Vec<Option<Vec<(f64, f64)>>>,
    /// Per pusher, the share of cells where it sticks.
    shares: Vec<f64>,
    /// Why no push sticks, when the grasp does not hold.
    note: Option<String>,
    /// On a table, what presses the object onto it and whether its
    /// friction holds the object (`output::table_sentence`), for the
    /// legend's column: the title has no room for it.
    table: Option<String>,
}

impl ConeSlice {
    /// Sample the slice `a` asks for.
    pub fn new(a: &PlotConeArgs) -> Result<Self, Invalid> {
        if let Some(r) = range_refusal(a.omega, -1e6, false, 1e6, "deg/s") {
            return Err(Invalid(format!("--omega: {r}")));
        }
        if let Some(r) = range_refusal(a.range, 0.0, true, 1e6, "mm/s") {
            return Err(Invalid(format!("--range: {r}")));
        }
        let s = Setup::new(&a.common)?;
        let sc = &s.scenario;
        let grasp = sc.grasp_at(&s.pose, s.grip);
        // At least the ±range square, at equal scales: the rectangle the
        // plot shows, in square cells.
        let (x, z) = super::equal_scales(0.0, 0.0, 2.0 * a.range, 2.0 * a.range);
        let step = (x.end - x.start) / CELLS as f64;
        let rows = ((z.end - z.start) / step).round() as usize;
        // Cell centres, columns left to right and rows top to bottom.
        let at = |row: usize, col: usize| {
            let vx = x.start + (col as f64 + 0.5) * step;
            let vz = z.end - (row as f64 + 0.5) * step;
            Twist::from_mm_deg(vx, vz, a.omega)
        };
        let holds = grasp.holds();
        let polys: Vec<Option<MotionCone>> = sc
            .pushers
            .iter()
            .map(|p| MotionCone::for_grasp(&grasp, &p.friction_cone).ok())
            .collect();
        let mut runs = Vec::new();
        let mut counts = vec![0usize; sc.pushers.len()];
        let mut inside = vec![vec![false; CELLS * rows]; sc.pushers.len()];
        for row in 0..rows {
            let mut run: Option<Run> = None;
            for col in 0..CELLS {
                let v = at(row, col);
                let mut mask = 0;
                for (i, p) in sc.pushers.iter().enumerate() {
                    if holds && sticks(&grasp, &p.friction_cone, v) {
                        mask |= 1 << i;
                        counts[i] += 1;
                    }
                    inside[i][row * CELLS + col] = polys[i].as_ref().is_some_and(|c| c.contains(v));
                }
                match &mut run {
                    Some(r) if r.mask == mask => r.to = col + 1,
                    _ => {
                        if let Some(r) = run.take().filter(|r| r.mask != 0) {
                            runs.push(r);
                        }
                        run = Some(Run {
                            row,
                            from: col,
                            to: col + 1,
                            mask,
                        });
                    }
                }
            }
            if let Some(r) = run.filter(|r| r.mask != 0) {
                runs.push(r);
            }
        }
        // A membership change between two neighbouring cells is a boundary
        // point, drawn where they meet.
        let corner = |row: f64, col: f64| (x.start + col * step, z.end - row * step);
        let boundaries = polys
            .iter()
            .zip(&inside)
            .map(|(poly, inside)| {
                poly.as_ref().map(|_| {
                    let mut pts = Vec::new();
                    for row in 0..rows {
                        for col in 0..CELLS {
                            let here = inside[row * CELLS + col];
                            if col + 1 < CELLS && here != inside[row * CELLS + col + 1] {
                                pts.push(corner(row as f64 + 0.5, col as f64 + 1.0));
                            }
                            if row + 1 < rows && here != inside[(row + 1) * CELLS + col] {
                                pts.push(corner(row as f64 + 1.0, col as f64 + 0.5));
                            }
                        }
                    }
                    pts
                })
            })
            .collect();
        // On a table nothing grips the object (DESIGN §3.3, §6.2): the
        // figure says what presses it, and that the table's friction, not a
        // grip, falls short.
        let table = on_table(sc);
        let note = (!holds).then(|| {
            if table {
                format!("{}: no push sticks", table_slips(sc, &grasp))
            } else {
                format!(
                    "the grasp does not hold the object at {} N (it needs {} N): no push sticks",
                    show_number(s.grip),
                    show_number(grasp.min_grip_to_hold())
                )
            }
        });
        let support = if table {
            format!("the table presses with {} N", fmt_force(s.grip))
        } else {
            format!("grip {} N", show_number(s.grip))
        };
        Ok(Self {
            title: format!(
                "{}: motion cones cut at ω = {} deg/s ({support}, pose [{}] mm, mm, deg)",
                sc.object.name,
                show_number(a.omega),
                s.pose
                    .to_display()
                    .map(|v| show_number(round_to(v, 3)))
                    .join(", ")
            ),
            names: sc.pushers.iter().map(|p| p.name.clone()).collect(),
            x,
            z,
            runs,
            boundaries,
            shares: counts.iter().map(|&n| n as f64 / (CELLS * rows) as f64).collect(),
            note,
            table: table.then(|| format!("The table {}.", table_sentence(sc, &grasp))),
        })
    }
}

/// Characters of the legend's 15 px text that fit its 320 px column, with
/// room to spare (Ubuntu Light averages about 7 px a character).
const LEGEND_CHARS: usize = 40;

/// Characters of the note's 18 px text that fit across the plot area.
const NOTE_CHARS: usize = 72;

/// `text` broken into lines of at most `width` characters at spaces (a
/// longer word gets a line of its own). By hand: plotters draws one line
/// per call, and this is all the figure needs of a wrapping crate.
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in text.split_whitespace() {
        match lines.last_mut() {
            Some(line) if line.chars().count() + 1 + word.chars().count() <= width => {
                line.push(' ');
                line.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}

/// Pusher colours of `mask`, averaged and lightened toward white.
fn fill(mask: u32, names: &[String]) -> RGBColor {
    let cs: Vec<RGBColor> = names
        .iter()
        .enumerate()
        .filter(|(i, _)| mask & (1 << i) != 0)
        .map(|(_, name)| colour(name))
        .collect();
    let n = cs.len().max(1) as f64;
    let mean = |f: fn(&RGBColor) -> u8| cs.iter().map(|c| f64::from(f(c))).sum::<f64>() / n;
    let light = |x: f64| (255.0 - 0.55 * (255.0 - x)).round() as u8;
    RGBColor(light(mean(|c| c.0)), light(mean(|c| c.1)), light(mean(|c| c.2)))
}

impl Figure for ConeSlice {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        let mut chart = super::chart(
            root,
            &self.title,
            (self.x.clone(), self.z.clone()),
            ("Vx [mm/s]", "Vz [mm/s]"),
        )?;
        let step = (self.x.end - self.x.start) / CELLS as f64;
        chart
            .draw_series(self.runs.iter().map(|r| {
                let x0 = self.x.start + r.from as f64 * step;
                let x1 = self.x.start + r.to as f64 * step;
                let z0 = self.z.end - r.row as f64 * step;
                Rectangle::new([(x0, z0), (x1, z0 - step)], fill(r.mask, &self.names).filled())
            }))
            .map_err(e)?;
        let mut items = Vec::new();
        for (i, name) in self.names.iter().enumerate() {
            let c = colour(name);
            items.push((
                Mark::Fill(fill(1 << i, &self.names)),
                format!(
                    "{name}: sticks ({:.1} % of the plane shown)",
                    100.0 * self.shares[i]
                ),
            ));
            if let Some(pts) = &self.boundaries[i] {
                let dark = RGBColor(c.0 / 2, c.1 / 2, c.2 / 2);
                chart
                    .draw_series(pts.iter().map(|&p| Circle::new(p, 1, dark.filled())))
                    .map_err(e)?;
                items.push((Mark::Dot(dark), format!("{name}: the polyhedral cone's edge")));
            }
        }
        super::legend(root, &items)?;
        if let Some(table) = &self.table {
            // Below the legend's rows, in its column (`legend`'s layout).
            let x = (super::SIZE.0 - super::LEGEND) as i32;
            let top = (super::TITLE + super::MARGIN) as i32 + 8 + 26 * items.len() as i32;
            let font = ("sans-serif", 15).into_font().color(&BLACK);
            for (k, line) in wrap(table, LEGEND_CHARS).iter().enumerate() {
                root.draw_text(line, &font, (x, top + 20 * k as i32)).map_err(e)?;
            }
        }
        if let Some(note) = &self.note {
            let font = ("sans-serif", 18).into_font().color(&RED);
            for (k, line) in wrap(note, NOTE_CHARS).iter().enumerate() {
                root.draw_text(line, &font, (90, 60 + 24 * k as i32)).map_err(e)?;
            }
        }
        Ok(())
    }

    fn axes(&self) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
        (self.x.clone(), self.z.clone())
    }

    fn shows(&self) -> String {
        let parts: Vec<String> = self
            .names
            .iter()
            .zip(&self.shares)
            .map(|(n, s)| format!("{n} sticks in {:.1} %", 100.0 * s))
            .collect();
        match &self.note {
            Some(note) => format!("cone slice: {note}"),
            None => format!("cone slice: {} of the (Vx, Vz) plane shown", parts.join(", ")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::wrap;

    #[test]
    fn wrapping_breaks_at_spaces_and_keeps_every_word() {
        let text = "the table's friction 0.5 cannot hold the object on the slope";
        let lines = wrap(text, 20);
        assert_eq!(
            lines,
            [
                "the table's friction",
                "0.5 cannot hold the",
                "object on the slope"
            ]
        );
        assert_eq!(lines.join(" "), text);
        // A word longer than the width has a line of its own.
        assert_eq!(wrap("a 0123456789 b", 4), ["a", "0123456789", "b"]);
        assert!(wrap("", 10).is_empty());
    }
}
