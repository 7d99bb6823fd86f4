//! Every sentence the viewer says about *what holds the object* and *what a
//! probe column means*, written in one place from [`GraspState`] and the
//! support, so the status line, the twist view's banner, the probe table and
//! the wrench-space lesson cannot contradict each other. The robust column
//! and the robust cone's sentence come from the core's robust verdicts in the
//! model (DESIGN §3.7).

use crate::model::{GraspState, Model, ProbeResult};
use motioncone_core::friction_cone::PusherShape;
use motioncone_core::gravity::{PlaneCase, SupportKind};
use motioncone_core::kinematics::rotate;
use motioncone_core::outcome::{Mode, Side, ride_along_words};
use motioncone_core::robust::Uncertainty;
use motioncone_core::spatial::perp;

/// The state of the grasp in words.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Verdict {
    /// One sentence: what holds the object.
    pub headline: String,
    /// What follows for the pushes and the cones.
    pub detail: String,
    /// False when the picture is not the usual "the support holds it".
    pub ok: bool,
}

/// The names of the pushers with sticking twists, for a sentence.
fn carriers(m: &Model) -> Vec<&str> {
    m.pushers
        .iter()
        .filter(|p| p.has_sticking_twists())
        .map(|p| p.name.as_str())
        .collect()
}

/// What holds the object at the model's configuration, and what follows.
pub fn verdict(m: &Model) -> Verdict {
    let table = m.support == SupportKind::Table;
    match m.state {
        GraspState::Lost => Verdict {
            headline: "Grasp lost: the finger patch is not wholly on the object at this q.".into(),
            detail: "The fingers' friction model needs the whole patch on the object, so a plan never \
                     goes here: no cone is drawn and no push is judged. Move q back (the start and goal \
                     buttons)."
                .into(),
            ok: false,
        },
        GraspState::Holds if table => {
            let headline = if m.weight > 0.0 {
                format!(
                    "The table carries the object: it presses with {:.2} N (the weight's part across the \
                     slope), and its friction holds the {:.2} N pull down the slope.",
                    m.grip, m.weight
                )
            } else {
                format!(
                    "The table carries the object: it presses with {:.2} N, the object's weight.",
                    m.grip
                )
            };
            let detail = if m.weight > 0.0 {
                "No grip force here: nothing grips the object, the table's friction resists the sliding. \
                 Each cone is the set of twists whose push sticks."
            } else {
                "No weight acts in the plane of the push, so each cone equals its gravity-free cone. No grip \
                 force here: nothing grips the object, the table's friction resists the sliding."
            };
            Verdict {
                headline,
                detail: detail.into(),
                ok: true,
            }
        }
        GraspState::Holds => Verdict {
            headline: format!(
                "The fingers hold the object: {:.2} N per finger; holding its {:.2} N weight needs ≥ {:.2} N.",
                m.grip, m.weight, m.min_grip
            ),
            detail: "A push inside a pusher's cone sticks to the pusher; a push outside it slips.".into(),
            ok: true,
        },
        GraspState::NeedsPusher => {
            let headline = if table {
                format!(
                    "The table's friction cannot hold the object on this slope: the {:.2} N pull down the \
                     slope is too strong.",
                    m.weight
                )
            } else {
                format!(
                    "The fingers alone cannot hold the object here: that needs ≥ {:.2} N per finger (now {:.2} N).",
                    m.min_grip, m.grip
                )
            };
            let names = carriers(m);
            let detail = if names.is_empty() {
                "No push sticks: every push slips, and the object slides down.".to_string()
            } else {
                format!(
                    "It stays in place only while a pusher carries part of its weight. Pushes by {} can \
                     stick: the cones drawn are the exact sets of twists that stick, found by the exact \
                     test. Polyhedral cones need a grasp that holds on its own, so there are none.",
                    names.join(", ")
                )
            };
            Verdict {
                headline,
                detail,
                ok: false,
            }
        }
    }
}

/// What the support is, for the gravity section: one sentence per setting.
pub fn support_sentence(m: &Model) -> String {
    match m.scenario.gravity.plane {
        PlaneCase::Vertical => "Held in the fingers in a vertical plane: the fingers' friction carries the \
                                whole weight."
            .into(),
        PlaneCase::Tilted(t) => format!(
            "Held in the fingers in a plane tilted {:.0}° from vertical: the fingers carry the weight's part \
             in the plane, m g cos(tilt).",
            t.to_degrees()
        ),
        PlaneCase::Horizontal => "Lying on a horizontal table, pushed in its plane: the table carries the \
                                  weight, nothing grips the object, and no weight acts in the plane."
            .into(),
        PlaneCase::Inclined(a) => format!(
            "Lying on a table inclined {:.0}°: the table presses with the weight's part across the slope, and \
             its friction must resist the part down the slope. Nothing grips the object.",
            a.to_degrees()
        ),
    }
}

/// Header of the probe table's last column.
pub fn interval_header(m: &Model) -> &'static str {
    match m.support {
        SupportKind::Fingers => "grip that makes it stick",
        SupportKind::Table => "what presses the object",
    }
}

/// Tooltip of that header.
pub fn interval_tip(m: &Model) -> &'static str {
    match m.support {
        SupportKind::Fingers => {
            "The grip forces (per finger) at which this twist's push sticks. More grip helps some pushes and \
             hurts others, so it is a range. Pure translations (ωy = 0) do not turn the fingers' patch, so \
             the patch radius does not change their verdict."
        }
        SupportKind::Table => {
            "On a table no grip force exists: the table presses with the weight, so this column only says \
             with how much."
        }
    }
}

/// The three verdict cells of one pusher's row: exact test, polyhedral
/// cone, and the last column.
pub fn probe_cells(m: &Model, r: Option<ProbeResult>) -> [String; 3] {
    if m.state == GraspState::Lost {
        return ["— (grasp lost)".into(), "—".into(), "—".into()];
    }
    let Some(r) = r else {
        return ["—".into(), "—".into(), "(zero twist)".into()];
    };
    let exact = if r.sticks { "sticks" } else { "slips" };
    let poly = match m.state {
        GraspState::Holds if r.in_polyhedral => "inside",
        GraspState::Holds => "outside",
        _ => "none here",
    };
    let last = match m.support {
        SupportKind::Table => format!("the table, {:.2} N", m.grip),
        SupportKind::Fingers => match r.interval {
            Some(iv) => match iv.max {
                Some(hi) => format!("{:.2} .. {:.2} N", iv.min, hi),
                None => format!("≥ {:.2} N", iv.min),
            },
            None => "none: slips at every grip".into(),
        },
    };
    [exact.into(), poly.into(), last]
}

/// The box as people write it: `±15 % friction, ±10 % grip, ±10 % mass`
/// (zero half-widths left out).
pub fn box_text(u: &Uncertainty) -> String {
    let parts: Vec<String> = [("friction", u.friction), ("grip", u.grip), ("mass", u.mass)]
        .into_iter()
        .filter(|(_, x)| *x > 0.0)
        .map(|(name, x)| format!("±{:.0} % {name}", x * 100.0))
        .collect();
    parts.join(", ")
}

/// Header of the probe table's robust column; `None` (no column) without a
/// box.
pub fn robust_header(m: &Model) -> Option<&'static str> {
    m.uncertainty.map(|_| "robust")
}

/// Tooltip of the robust column's header.
pub fn robust_tip(m: &Model) -> String {
    let u = m.uncertainty.map(|u| box_text(&u)).unwrap_or_default();
    format!(
        "Does this push stick for every friction, grip and mass in the box ({u})? Decided exactly by two \
         stick tests, at the box's weakest and strongest corners (Robust, in the Glossary)."
    )
}

/// The robust cell of one pusher's row; `None` without a box.
pub fn robust_cell(m: &Model, r: Option<ProbeResult>) -> Option<String> {
    m.uncertainty?;
    if m.state == GraspState::Lost {
        return Some("—".into());
    }
    Some(match r.and_then(|r| r.robust) {
        Some(true) => "sticks for all".into(),
        Some(false) => "slips for some".into(),
        None => "—".into(),
    })
}

/// What the twist view says about the robust cones; `None` without a box.
pub fn robust_sentence(m: &Model) -> Option<String> {
    let u = m.uncertainty?;
    let b = box_text(&u);
    Some(match m.robust_holds {
        // Not "no robust push": where the support alone fails, a push can
        // still stick for the whole box if its pusher carries the rest of
        // the weight (a robust plan's pushes do); there is only no cone.
        Some(false) => format!(
            "At the weakest corner of the box ({b}) {} cannot hold the object here: the pushes that stick \
             for the whole box form no cone to draw. A push sticks for all of it only if its pusher carries \
             the rest of the weight, which the exact robust test decides push by push.",
            match m.support {
                SupportKind::Fingers => "the fingers alone",
                SupportKind::Table => "the table's friction alone",
            }
        ),
        _ => format!(
            "Dark inner surface: the robust cone, the pushes that stick for every member of the box ({b})."
        ),
    })
}

/// A direction in the grasp picture (gripper frame, z up) in one word.
fn direction_word(d: motioncone_core::spatial::Vec2) -> &'static str {
    if d.x.abs() >= d.y.abs() {
        if d.x >= 0.0 { "right" } else { "left" }
    } else if d.y >= 0.0 {
        "up"
    } else {
        "down"
    }
}

/// What the object does in `mode` against pusher `i` at the model's pose,
/// in words a reader can check against the grasp picture: ends and
/// directions are named as they lie there, not by the file's `a`, `b`, `±t`,
/// and a slide's direction says its frame (the object's motion relative to
/// the pusher, as the grasp view is drawn). Riding along is worded for the
/// support: in the fingers, or on a table (the core's
/// [`ride_along_words`]).
pub fn mode_words(m: &Model, i: usize, mode: Mode) -> String {
    let Some(p) = m.scenario.pushers.get(i) else {
        return String::new();
    };
    let turn = |v: motioncone_core::spatial::Vec2| rotate(m.pose.theta, v);
    let slide = |s: Side| direction_word(turn(perp(p.normal) * s.sign()));
    let end = |k: usize| match p.shape {
        PusherShape::Line(a, b) => {
            let (this, other) = if k == 0 { (a, b) } else { (b, a) };
            let d = turn(this - other);
            let word = match direction_word(d) {
                "up" => "upper",
                "down" => "lower",
                w => w,
            };
            format!("its {word} end")
        }
        PusherShape::Point(_) => "the contact".into(),
    };
    match mode {
        Mode::Stick => "sticks".into(),
        Mode::RideAlong => format!("{}, off the pusher", ride_along_words(m.support)),
        Mode::Slide(s) => format!(
            "slides {} along the pusher (relative to the pusher, in the grasp view)",
            slide(s)
        ),
        Mode::Pivot { end: k, slide: None } => format!("pivots about {}", end(k)),
        Mode::Pivot {
            end: k,
            slide: Some(s),
        } => {
            format!(
                "pivots about {}, sliding {} (relative to the pusher, in the grasp view)",
                end(k),
                slide(s)
            )
        }
    }
}

/// The probe table's "what happens" cell for pusher `i`: `sticks
/// (certain)`, `ambiguous: sticks, or …` when other outcomes are also
/// consistent (the purple of the twist view), or
/// what the object does instead of sticking (DESIGN §3.8).
pub fn outcome_cell(m: &Model, i: usize) -> String {
    let Some(p) = m.pushers.get(i) else {
        return String::new();
    };
    if m.state == GraspState::Lost || p.probe.is_none() {
        return "—".into();
    }
    let words: Vec<String> = p
        .outcomes
        .iter()
        .filter(|o| o.mode != Mode::Stick)
        .map(|o| mode_words(m, i, o.mode))
        .collect();
    let sticks = p.outcomes.first().is_some_and(|o| o.mode == Mode::Stick);
    match (sticks, words.is_empty()) {
        (true, true) => "sticks (certain)".into(),
        (true, false) => format!("ambiguous: sticks, or {}", words.join(", or ")),
        (false, false) => words.join(", or "),
        (false, true) => match m.support {
            SupportKind::Fingers => {
                "slips, and nothing holds the weight: the object slides down in the fingers"
            }
            SupportKind::Table => "slips, and nothing holds the object on the slope: it slides down",
        }
        .into(),
    }
}

/// What a push that sticks does, in the support's words: the object keeps
/// to the pusher and so moves in the grasp (or over the table) by the
/// probe twist, as the grasp view's grey ghost shows.
pub fn stick_words(m: &Model) -> &'static str {
    match m.support {
        SupportKind::Fingers => "sticks: the object stays on the pusher and slides in the fingers",
        SupportKind::Table => "sticks: the object moves with the pusher, sliding over the table",
    }
}

/// The grasp view's sentence under its ghosts: per pusher with a probe
/// verdict, what its push does first: [`stick_words`] where it sticks,
/// else the first other outcome (DESIGN §3.8). `None` where nothing is
/// judged.
pub fn probe_motion_sentence(m: &Model) -> Option<String> {
    if m.state == GraspState::Lost {
        return None;
    }
    let parts: Vec<String> = (0..m.pushers.len())
        .filter_map(|i| {
            let p = &m.pushers[i];
            let r = p.probe?;
            let words = if r.sticks {
                stick_words(m).to_string()
            } else {
                match p.outcomes.first() {
                    Some(o) => mode_words(m, i, o.mode),
                    None => outcome_cell(m, i),
                }
            };
            Some(format!("{} {words}", p.name))
        })
        .collect();
    (!parts.is_empty()).then(|| parts.join("; "))
}

/// The probe's outcome for every pusher in one sentence, under the probe
/// table: `What happens: left rides along …; right sticks (certain); …`.
/// `None` where nothing is judged (a zero probe, a lost grasp).
pub fn outcome_sentence(m: &Model) -> Option<String> {
    let parts: Vec<String> = (0..m.pushers.len())
        .filter(|&i| m.pushers[i].probe.is_some() && m.state != GraspState::Lost)
        .map(|i| format!("{} {}", m.pushers[i].name, outcome_cell(m, i)))
        .collect();
    (!parts.is_empty()).then(|| format!("What happens: {}.", parts.join("; ")))
}

/// The twist view's toggle of the purple layer: what purple means, in the
/// one word it has everywhere.
pub const AMBIGUOUS_LAYER: &str = "ambiguous (purple): may also slip or ride along";

/// That toggle's tooltip, in the support's words.
pub fn ambiguous_tip(m: &Model) -> String {
    format!(
        "Ambiguous pushes: they can stick, but other outcomes balance the forces as well, such as: the \
         object {} while the pusher falls away. Purple means this and nothing else (Certain, in the \
         Glossary).",
        ride_along_words(m.support)
    )
}

/// What the twist view says about the pushes that may stick but need not
/// (purple: more than one outcome); `None` when no pusher has any.
pub fn uncertain_sentence(m: &Model) -> Option<String> {
    let parts: Vec<String> = m
        .pushers
        .iter()
        .enumerate()
        .filter_map(|(i, p)| {
            let u = p.uncertain.as_ref().filter(|u| !u.region.is_empty())?;
            let others: Vec<String> = u
                .others
                .iter()
                .map(|o| base_form(&mode_words(m, i, *o)))
                .collect();
            Some(format!(
                "{}: {:.1} % of its cone, where the object may also {}",
                p.name,
                u.share * 100.0,
                others.join(", or ")
            ))
        })
        .collect();
    (!parts.is_empty()).then(|| {
        format!(
            "Purple, ambiguous: pushes with more than one outcome, which may stick but need not. {}.",
            parts.join("; ")
        )
    })
}

/// `slides up` → `slide up`: the verb after "may".
fn base_form(words: &str) -> String {
    let (verb, rest) = words.split_once(' ').unwrap_or((words, ""));
    let verb = verb.strip_suffix('s').unwrap_or(verb);
    if rest.is_empty() {
        verb.into()
    } else {
        format!("{verb} {rest}")
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)] // a test's unwrap is its assertion
mod tests {
    use super::*;
    use crate::model::t_shape;

    fn model_on(plane: &str) -> Model {
        let mut st = t_shape();
        crate::ui::controls::set_plane(&mut st, plane);
        st.model().unwrap()
    }

    /// Every sentence that can name riding along.
    fn ride_sentences(m: &Model) -> Vec<String> {
        let mut all = vec![
            mode_words(m, 0, Mode::RideAlong),
            ambiguous_tip(m),
            outcome_sentence(m).unwrap_or_default(),
            probe_motion_sentence(m).unwrap_or_default(),
        ];
        all.extend((0..m.pushers.len()).map(|i| outcome_cell(m, i)));
        all
    }

    #[test]
    fn on_a_horizontal_table_nothing_rides_along_in_the_fingers() {
        let m = model_on("horizontal");
        assert_eq!(m.support, SupportKind::Table);
        assert_eq!(
            mode_words(&m, 0, Mode::RideAlong),
            "stays put on the table, off the pusher"
        );
        // The default probe: left's push only pulls the pusher away.
        assert_eq!(
            m.pushers[0].outcomes.first().map(|o| o.mode),
            Some(Mode::RideAlong)
        );
        for s in ride_sentences(&m) {
            assert!(!s.contains("fingers"), "{s}");
        }
        assert!(outcome_cell(&m, 0).starts_with("stays put on the table"));
        // In a grasp it does ride along in the fingers.
        let g = model_on("vertical");
        assert_eq!(
            mode_words(&g, 0, Mode::RideAlong),
            "rides along in the fingers, off the pusher"
        );
    }

    #[test]
    fn a_slide_says_in_which_frame_its_direction_is() {
        let m = model_on("vertical");
        for s in [Side::Plus, Side::Minus] {
            let w = mode_words(&m, 2, Mode::Slide(s));
            assert!(
                w.ends_with("along the pusher (relative to the pusher, in the grasp view)"),
                "{w}"
            );
            let w = mode_words(
                &m,
                2,
                Mode::Pivot {
                    end: 1,
                    slide: Some(s),
                },
            );
            assert!(w.ends_with("(relative to the pusher, in the grasp view)"), "{w}");
        }
        // The bottom pusher's tangent is horizontal in the picture at θ = 0.
        let words = [Side::Plus, Side::Minus].map(|s| mode_words(&m, 2, Mode::Slide(s)));
        assert!(words.iter().any(|w| w.starts_with("slides left")), "{words:?}");
        assert!(words.iter().any(|w| w.starts_with("slides right")), "{words:?}");
    }

    #[test]
    fn a_push_that_sticks_says_what_the_object_does() {
        let m = model_on("vertical");
        // The default probe sticks for right.
        assert!(m.pushers[1].probe.is_some_and(|r| r.sticks));
        let s = probe_motion_sentence(&m).unwrap();
        assert!(
            s.contains("right sticks: the object stays on the pusher and slides in the fingers"),
            "{s}"
        );
        assert!(s.contains("left rides along in the fingers"), "{s}");
        // On the table, a probe some pusher's contact sticks to.
        let mut st = t_shape();
        crate::ui::controls::set_plane(&mut st, "horizontal");
        st.probe = [1.0, 10.0, 5.0];
        let t = st.model().unwrap();
        let i = t.pushers.iter().position(|p| p.probe.is_some_and(|r| r.sticks));
        let name = &t.pushers[i.expect("a pusher sticks")].name;
        let s = probe_motion_sentence(&t).unwrap();
        assert!(
            s.contains(&format!(
                "{name} sticks: the object moves with the pusher, sliding over the table"
            )),
            "{s}"
        );
    }

    #[test]
    fn purple_is_called_ambiguous_and_only_that() {
        let m = model_on("vertical");
        assert!(AMBIGUOUS_LAYER.starts_with("ambiguous (purple)"));
        assert!(ambiguous_tip(&m).contains("Purple means this and nothing else"));
        // (A cell with more than one outcome, "ambiguous: sticks, or …", is
        // checked on screen in tests/outcomes.rs.)
    }
}
