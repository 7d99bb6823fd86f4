//! A [`ScenarioFile`] written back as TOML (DESIGN §5.9): the format's
//! sections in its order (`[object]`, `[grasp]`, `[gravity]`, each
//! `[[pusher]]`, `[task]`, `[uncertainty]`), one field per line with its unit
//! in a comment, absent optional fields left out. What the viewer's *Save as
//! TOML* writes, what a link's `toml=` carries, and what
//! `Scenario.to_toml()` returns in Python; reading it back gives the same
//! file (`scenario::tests`, and the viewer's round-trip test through `mcone`).
//!
//! Written by hand rather than through `toml::to_string`: that one puts every
//! field on one line with no units, and prints `-15.0` for the `-15` of a
//! hand-written outline.

use super::file::{PusherFile, ScenarioFile};
use std::fmt::Write;

/// A number as the files write it: integers without a decimal point, other
/// values in Rust's shortest round-trip form, very large or very small ones
/// in exponent form (valid TOML floats; never a 300-digit literal).
fn num(v: f64) -> String {
    let a = v.abs();
    if v.fract() == 0.0 && a < 1e15 {
        format!("{}", v + 0.0)
    } else if (1e-5..1e15).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

fn pair(p: [f64; 2]) -> String {
    format!("[{}, {}]", num(p[0]), num(p[1]))
}

fn triple(p: [f64; 3]) -> String {
    format!("[{}, {}, {}]", num(p[0]), num(p[1]), num(p[2]))
}

/// A TOML basic string (quotes, backslashes and control characters escaped).
fn string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            c if c.is_control() => {
                let _ = write!(out, "\\u{:04X}", u32::from(c));
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// Appends `key = value  # comment` when `value` is given.
fn line(out: &mut String, key: &str, value: Option<String>, comment: &str) {
    if let Some(v) = value {
        let kv = format!("{key} = {v}");
        if comment.is_empty() {
            let _ = writeln!(out, "{kv}");
        } else {
            let _ = writeln!(out, "{kv:<24} # {comment}");
        }
    }
}

fn pusher(out: &mut String, p: &PusherFile) {
    let _ = writeln!(out, "\n[[pusher]]");
    line(out, "name", Some(string(&p.name)), "");
    line(out, "a", p.a.map(pair), "line pusher: one end, mm");
    line(out, "b", p.b.map(pair), "line pusher: the other end, mm");
    line(out, "at", p.at.map(pair), "point pusher, mm");
    line(
        out,
        "normal",
        Some(pair(p.normal)),
        "the direction it pushes the object",
    );
    line(
        out,
        "friction",
        Some(num(p.friction)),
        "pusher/object Coulomb coefficient",
    );
}

impl ScenarioFile {
    /// This file as TOML text that reads back to an equal `ScenarioFile`
    /// (DESIGN §5.9). The text does not depend on how the file was written
    /// (comments and layout of the original are not kept).
    pub fn to_toml(&self) -> String {
        let mut out = String::from("# A motioncone scenario (docs/DESIGN.md §5): mm, g, N, degrees.\n");
        let o = &self.object;
        let _ = writeln!(out, "\n[object]");
        line(&mut out, "name", Some(string(&o.name)), "");
        let _ = writeln!(out, "# The outline, mm, counter-clockwise.\npolygon = [");
        for row in o.polygon.chunks(4) {
            let cells: Vec<String> = row.iter().map(|p| pair(*p)).collect();
            let _ = writeln!(out, "  {},", cells.join(", "));
        }
        let _ = writeln!(out, "]");
        line(&mut out, "mass", Some(num(o.mass)), "g");
        line(&mut out, "com", o.com.map(pair), "centre of mass, mm");

        let g = &self.grasp;
        let _ = writeln!(out, "\n[grasp]");
        line(
            &mut out,
            "at",
            Some(pair(g.at)),
            "finger patch centre at q = 0, mm",
        );
        line(&mut out, "force", g.force.map(num), "grip per finger, N");
        line(
            &mut out,
            "friction",
            Some(num(g.friction)),
            "finger/object Coulomb coefficient",
        );
        line(&mut out, "patch_radius", Some(num(g.patch_radius)), "mm");
        line(&mut out, "c", g.c.map(num), "limit-surface constant");
        line(&mut out, "fingers", g.fingers.map(|f| f.to_string()), "");

        if let Some(gr) = &self.gravity {
            let _ = writeln!(out, "\n[gravity]");
            line(&mut out, "g", gr.g.map(num), "m/s²");
            line(
                &mut out,
                "direction",
                gr.direction.map(pair),
                "in the plane, object axes",
            );
            line(&mut out, "plane", gr.plane.as_deref().map(string), "");
            line(&mut out, "angle", gr.angle.map(num), "deg");
        }

        for p in &self.pusher {
            pusher(&mut out, p);
        }

        let t = &self.task;
        let _ = writeln!(out, "\n[task]");
        line(&mut out, "start", t.start.map(triple), "X mm, Z mm, θ deg");
        line(&mut out, "goal", Some(triple(t.goal)), "X mm, Z mm, θ deg");
        line(
            &mut out,
            "tolerance",
            t.tolerance.map(triple),
            "X mm, Z mm, θ deg",
        );

        if let Some(u) = &self.uncertainty {
            let _ = writeln!(out, "\n[uncertainty]");
            line(&mut out, "friction", u.friction.map(num), "relative half-width");
            line(&mut out, "grip", u.grip.map(num), "relative half-width");
            line(&mut out, "mass", u.mass.map(num), "relative half-width");
        }
        out
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)] // exact values are the point here
mod tests {
    use super::*;

    /// Every shipped file reads back equal, and so does its text again.
    #[test]
    fn the_shipped_files_read_back_equal() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/scenarios");
        let mut n = 0;
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_none_or(|e| e != "toml") {
                continue;
            }
            let text = std::fs::read_to_string(&path).unwrap();
            let file: ScenarioFile = toml::from_str(&text).unwrap();
            let written = file.to_toml();
            let back: ScenarioFile =
                toml::from_str(&written).unwrap_or_else(|e| panic!("{path:?}: {e}\n{written}"));
            assert_eq!(back, file, "{path:?}");
            assert_eq!(back.to_toml(), written, "{path:?}");
            n += 1;
        }
        assert!(n >= 7, "only {n} files");
    }

    #[test]
    fn numbers_are_short_and_valid_toml() {
        assert_eq!(num(-15.0), "-15");
        assert_eq!(num(-0.0), "0");
        assert_eq!(num(0.5), "0.5");
        assert_eq!(num(1e300), "1e300");
        assert_eq!(num(1e-308), "1e-308");
        for v in [1e300, 1e-308, 0.1 + 0.2, -3.25e-7, 123_456.789] {
            let back: toml::Value = toml::from_str(&format!("x = {}", num(v))).unwrap();
            assert_eq!(back["x"].as_float(), Some(v), "{v}");
        }
    }

    #[test]
    fn names_with_quotes_survive() {
        let dir = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../assets/scenarios/t-shape-regrasp.toml"
        );
        let mut file: ScenarioFile = toml::from_str(&std::fs::read_to_string(dir).unwrap()).unwrap();
        file.object.name = "a \"T\" \\ with\ttabs\nand lines\u{7}".into();
        let back: ScenarioFile = toml::from_str(&file.to_toml()).unwrap();
        assert_eq!(back, file);
    }
}
