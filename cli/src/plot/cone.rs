//! `mcone plot cone`: every pusher's exact motion cone (DESIGN §3.4) cut by
//! the plane of one ω, and the paper's polyhedral cone (§3.5) in the same
//! plane, as the core's closed polylines (`cone_cut`, §3.9): the exact cuts
//! filled (translucent, so where two cones overlap their colours blend),
//! the polyhedral ones outlined. A twist's verdict depends on its direction
//! only, so at ω = 0 each cut is a union of wedges from the origin; at
//! another ω it is the cone's cross-section. The shares printed are the
//! exact cuts' areas over the rectangle's.

use super::{Figure, Mark, colour};
use crate::Invalid;
use crate::args::PlotConeArgs;
use crate::output::{Setup, fmt_force, on_table, table_sentence, table_slips};
use motioncone_core::cone_cut::{self, Cut, Piece, Plane, Window};
use motioncone_core::units::{range_refusal, round_to, show_number};
use motioncone_core::{MotionCone, Twist};
use plotters::coord::Shift;
use plotters::prelude::*;

/// The figure.
pub struct ConeSlice {
    title: String,
    names: Vec<String>,
    /// The rectangle drawn and cut (mm/s).
    x: std::ops::Range<f64>,
    z: std::ops::Range<f64>,
    /// Per pusher, its exact cone's cut (m/s); empty when nothing sticks.
    exact: Vec<Cut>,
    /// Per pusher, its polyhedral cone's cut (m/s), or `None` when it has
    /// no polyhedral cone here.
    polyhedral: Vec<Option<Cut>>,
    /// Per pusher, the share of the rectangle where it sticks.
    shares: Vec<f64>,
    /// Why no push sticks, when the grasp does not hold.
    note: Option<String>,
    /// On a table, what presses the object onto it and whether its
    /// friction holds the object (`output::table_sentence`), for the
    /// legend's column: the title has no room for it.
    table: Option<String>,
}

/// One closed ring of points (mm/s) per piece of a cut: the outer ring
/// with each hole joined to it by a two-way bridge from the hole's
/// rightmost vertex to the outer edge first met to its right, so one
/// polygon (plotters fills no holes) covers the piece and leaves its holes.
fn ring(piece: &Piece) -> Vec<(f64, f64)> {
    let mut outer: Vec<[f64; 2]> = piece.outer.clone();
    for hole in &piece.holes {
        let Some((k, h)) = hole
            .iter()
            .copied()
            .enumerate()
            .max_by(|a, b| a.1[0].total_cmp(&b.1[0]))
        else {
            continue;
        };
        // The nearest crossing of the ray from h toward +x with the ring.
        let mut best: Option<(f64, usize, [f64; 2])> = None;
        for i in 0..outer.len() {
            let (a, b) = (outer[i], outer[(i + 1) % outer.len()]);
            if (a[1] > h[1]) != (b[1] > h[1]) {
                let x = a[0] + (h[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
                if x >= h[0] && best.is_none_or(|(bx, _, _)| x < bx) {
                    best = Some((x, i, [x, h[1]]));
                }
            }
        }
        let Some((_, i, q)) = best else { continue };
        let mut bridged: Vec<[f64; 2]> = outer[..=i].to_vec();
        bridged.push(q);
        bridged.extend((0..=hole.len()).map(|j| hole[(k + j) % hole.len()]));
        bridged.push(q);
        bridged.extend_from_slice(&outer[i + 1..]);
        outer = bridged;
    }
    outer.iter().map(|p| (p[0] * 1e3, p[1] * 1e3)).collect()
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
        // plot shows.
        let (x, z) = super::equal_scales(0.0, 0.0, 2.0 * a.range, 2.0 * a.range);
        let holds = grasp.holds();
        let plane = Plane {
            omega: Twist::from_mm_deg(0.0, 0.0, a.omega).angular(),
            length: sc.object.characteristic_length(),
        };
        let window = Window::Rect {
            min: [x.start * 1e-3, z.start * 1e-3],
            max: [x.end * 1e-3, z.end * 1e-3],
        };
        let exact: Vec<Cut> = (sc.pushers.iter())
            .map(|p| {
                if holds {
                    cone_cut::exact(&grasp, &p.friction_cone, &plane, &window)
                } else {
                    Cut::default()
                }
            })
            .collect();
        let polyhedral = (sc.pushers.iter())
            .map(|p| {
                MotionCone::for_grasp(&grasp, &p.friction_cone)
                    .ok()
                    .map(|c| cone_cut::polyhedral(&c, &plane, &window))
            })
            .collect();
        let shares = exact.iter().map(|c| c.area() / window.area()).collect();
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
            exact,
            polyhedral,
            shares,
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

/// Pusher `name`'s colour lightened toward white, as its exact cone is
/// filled where no other cone overlaps it.
fn light(name: &str) -> RGBColor {
    let c = colour(name);
    let l = |x: u8| (255.0 - FILL_ALPHA * (255.0 - f64::from(x))).round() as u8;
    RGBColor(l(c.0), l(c.1), l(c.2))
}

/// Opacity of the exact cones' fills: overlapping cones blend.
const FILL_ALPHA: f64 = 0.45;

impl Figure for ConeSlice {
    /// The figure but the exact cuts' fills ([`Figure::fills`]).
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        let mut chart = super::chart(
            root,
            &self.title,
            (self.x.clone(), self.z.clone()),
            ("Vx [mm/s]", "Vz [mm/s]"),
        )?;
        let mut items = Vec::new();
        for (i, name) in self.names.iter().enumerate() {
            let c = colour(name);
            items.push((
                Mark::Fill(light(name)),
                format!(
                    "{name}: sticks ({:.1} % of the plane shown)",
                    100.0 * self.shares[i]
                ),
            ));
            if let Some(cut) = &self.polyhedral[i] {
                let dark = RGBColor(c.0 / 2, c.1 / 2, c.2 / 2);
                chart
                    .draw_series(cut.loops.iter().map(|l| {
                        let mut pts: Vec<(f64, f64)> = l.iter().map(|p| (p[0] * 1e3, p[1] * 1e3)).collect();
                        pts.extend(pts.first().copied());
                        PathElement::new(pts, dark.stroke_width(2))
                    }))
                    .map_err(e)?;
                items.push((Mark::Line(dark, 2), format!("{name}: the polyhedral cone's edge")));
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

    fn fills(&self) -> Vec<super::AreaFill> {
        let mut out = Vec::new();
        for (name, cut) in self.names.iter().zip(&self.exact) {
            for p in cut.pieces() {
                out.push(super::AreaFill {
                    ring: ring(&p),
                    colour: colour(name),
                    alpha: FILL_ALPHA,
                });
            }
        }
        out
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
