//! Pushers added, removed and switched between a point and a line, by the
//! side panel's buttons. Names and frictions are edited in place there;
//! the core refuses an empty or repeated name and an outline with no pusher.

use super::normal_file;
use super::outline::{Mm, along, edge, free_stretch, inward, lerp, tidy};
use motioncone_core::scenario::ScenarioFile;
use motioncone_core::scenario::file::PusherFile;

/// How long a point pusher switched to a line is (mm), where its face has
/// the room.
pub const LINE_MM: f64 = 10.0;

/// The friction of a pusher added to a file with none to copy.
const DEFAULT_FRICTION: f64 = 0.5;

/// A pusher's contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// One point (`at`).
    Point,
    /// A segment of a face (`a`, `b`).
    Line,
}

/// What pusher `p` is in the file.
pub fn kind(p: &PusherFile) -> Kind {
    if p.at.is_some() { Kind::Point } else { Kind::Line }
}

/// The first name `pusher N` no pusher of `file` has.
fn fresh_name(file: &ScenarioFile) -> String {
    (file.pusher.len() + 1..)
        .map(|n| format!("pusher {n}"))
        .find(|name| file.pusher.iter().all(|p| &p.name != name))
        .unwrap_or_default()
}

/// Add a point pusher in the middle of the outline's longest stretch free
/// of pushers, pushing along its face's inward normal, with the last
/// pusher's friction.
pub fn add(file: &mut ScenarioFile) {
    let poly = &file.object.polygon;
    if poly.len() < 3 {
        return;
    }
    let len = |k: usize| {
        let (a, b) = edge(poly, k);
        (b[0] - a[0]).hypot(b[1] - a[1])
    };
    let best = (0..poly.len())
        .filter_map(|k| free_stretch(file, k).map(|(s, e)| (k, s, e)))
        .max_by(|x, y| ((x.2 - x.1) * len(x.0)).total_cmp(&((y.2 - y.1) * len(y.0))));
    let (k, s, e) = best.unwrap_or((0, 0.0, 1.0));
    let (a, b) = edge(poly, k);
    let friction = file.pusher.last().map_or(DEFAULT_FRICTION, |p| p.friction);
    let p = PusherFile {
        name: fresh_name(file),
        a: None,
        b: None,
        at: Some(tidy(lerp(a, b, 0.5 * (s + e)))),
        normal: normal_file(inward(a, b)),
        friction,
    };
    file.pusher.push(p);
}

/// Remove pusher `i`. The core refuses a file with none left, with its reason.
pub fn remove(file: &mut ScenarioFile, i: usize) {
    if i < file.pusher.len() {
        file.pusher.remove(i);
    }
}

/// Make pusher `i` a point at the middle of its line, or a line of
/// [`LINE_MM`] about its point along its face (shorter where the face ends).
pub fn set_kind(file: &mut ScenarioFile, i: usize, to: Kind) {
    let poly = file.object.polygon.clone();
    let Some(p) = file.pusher.get_mut(i) else {
        return;
    };
    match (kind(p), to, p.a, p.b, p.at) {
        (Kind::Line, Kind::Point, Some(a), Some(b), _) => {
            p.at = Some(tidy(lerp(a, b, 0.5)));
            (p.a, p.b) = (None, None);
        }
        (Kind::Point, Kind::Line, _, _, Some(at)) => {
            let Some((k, t)) = (0..poly.len()).find_map(|k| {
                let (a, b) = edge(&poly, k);
                along(a, b, at).map(|t| (k, t))
            }) else {
                return;
            };
            let (a, b): (Mm, Mm) = edge(&poly, k);
            let half = 0.5 * LINE_MM / (b[0] - a[0]).hypot(b[1] - a[1]);
            p.a = Some(tidy(lerp(a, b, (t - half).max(0.0))));
            p.b = Some(tidy(lerp(a, b, (t + half).min(1.0))));
            p.at = None;
        }
        _ => {}
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)] // exact values are the point here
mod tests {
    use super::*;

    use crate::model::t_shape as t;

    #[test]
    fn an_added_pusher_is_a_valid_point_on_the_longest_free_stretch() {
        let mut st = t();
        add(&mut st.file);
        let p = st.file.pusher.last().unwrap();
        // The T's top, 70 mm, is free: its middle, pushing down.
        assert_eq!(
            (p.name.as_str(), p.at, p.normal),
            ("pusher 4", Some([0.0, 25.0]), [0.0, -1.0])
        );
        assert_eq!(p.friction, 0.8);
        assert!(st.scenario().is_ok(), "{:?}", st.scenario().err());
        add(&mut st.file);
        assert_eq!(st.file.pusher.last().unwrap().name, "pusher 5");
        assert!(st.scenario().is_ok(), "{:?}", st.scenario().err());
    }

    /// Pushers added in the editor take the colours the T's three do not
    /// use, none purple (the purple means "more than one outcome").
    #[test]
    fn added_pushers_get_the_free_colours_and_none_is_purple() {
        use motioncone_core::palette::{AMBIGUOUS, PALETTE, pusher_color};
        let mut st = t();
        for _ in 0..3 {
            add(&mut st.file);
        }
        let colours: Vec<[f32; 3]> = st.file.pusher.iter().map(|p| pusher_color(&p.name)).collect();
        for (i, c) in colours.iter().enumerate() {
            assert!(
                !colours[..i].contains(c),
                "{} repeats a colour",
                st.file.pusher[i].name
            );
            assert!(PALETTE.contains(c) && *c != AMBIGUOUS);
        }
        // Removing one does not recolour the others.
        remove(&mut st.file, 1);
        let after: Vec<[f32; 3]> = st.file.pusher.iter().map(|p| pusher_color(&p.name)).collect();
        assert_eq!(after, [&colours[..1], &colours[2..]].concat());
    }

    #[test]
    fn a_line_becomes_its_middle_point_and_back() {
        let mut st = t();
        set_kind(&mut st.file, 0, Kind::Point);
        assert_eq!(st.file.pusher[0].at, Some([-35.0, 15.0]));
        assert_eq!(kind(&st.file.pusher[0]), Kind::Point);
        assert!(st.scenario().is_ok());
        set_kind(&mut st.file, 0, Kind::Line);
        let p = &st.file.pusher[0];
        // The face runs down from [-35, 25]: 10 mm about z = 15.
        assert_eq!((p.a, p.b), (Some([-35.0, 20.0]), Some([-35.0, 10.0])));
        assert!(st.scenario().is_ok());
    }

    #[test]
    fn removing_the_last_pusher_is_refused_by_the_core() {
        let mut st = t();
        for _ in 0..3 {
            remove(&mut st.file, 0);
        }
        let e = st.scenario().unwrap_err();
        assert_eq!(e.field, "pusher");
    }
}
