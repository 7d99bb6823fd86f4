//! The colour each pusher has in every picture: the viewer's views and
//! `mcone plot`'s figures. It is not mechanics, but it lives here, the one
//! crate both depend on, so a pusher is the same colour on screen and on
//! paper without the command-line tool depending on the GPU viewer.
//!
//! A pusher's colour is a function of its **name** alone, so it keeps its
//! colour when other pushers are added, removed or reordered (in the
//! editor, or between two files that share names). The palette is Okabe
//! and Ito's colour-blind-safe set without its black (the axes and the
//! robust cones are dark) and without its reddish purple, and with no other
//! purple: purple means one thing in every view, a push with more than one
//! consistent outcome ([`AMBIGUOUS`]).

/// The pusher colours (gamma-encoded RGB in `[0, 1]`), from Okabe & Ito's
/// set: orange, blue, bluish green, vermillion, sky blue, and a brown in
/// place of their yellow, which does not show on the viewer's light
/// background (a test checks that every pair stays apart for a deuteranope
/// and a protanope too).
pub const PALETTE: [[f32; 3]; 6] = [
    [0.90, 0.62, 0.00],
    [0.00, 0.45, 0.70],
    [0.00, 0.62, 0.45],
    [0.84, 0.37, 0.00],
    [0.34, 0.71, 0.91],
    [0.55, 0.34, 0.16],
];

/// The colour of the pushes that may stick but need not, where the object
/// has more than one consistent outcome (DESIGN §3.8): a violet purple none
/// of the pusher colours is near, to normal sight or red-green blind (the
/// duller purple it replaced looked like the blue to a deuteranope), kept
/// for that meaning alone; its text on white keeps a 4.5:1 contrast.
pub const AMBIGUOUS: [f32; 3] = [0.70, 0.0, 1.0];

/// The names the shipped scenarios and the editor's templates use, each
/// with its own slot, so that no two pushers of one shipped file share a
/// colour (a test checks every file). Left, right and bottom keep the
/// orange, blue and green they always had.
const NAMED: [(&str, usize); 6] = [
    ("left", 0),
    ("right", 1),
    ("bottom", 2),
    ("top", 3),
    ("web", 4),
    ("end", 5),
];

/// Colour of the pusher called `name` (gamma-encoded RGB in `[0, 1]`),
/// shared by every view. The shipped names (top, left, …) have fixed slots; the
/// editor's `pusher N` takes slot `N − 1`, so the three it adds to a
/// template (left, right, bottom) are the other three colours; any other
/// name is hashed (FNV-1a, stable across builds and platforms, unlike the
/// standard library's hasher), so a name means one colour everywhere. Two
/// pushers of a file can still share a colour (six colours cannot tell
/// every set of names apart, e.g. `top` and `pusher 4`); their names are
/// always written next to them.
pub fn pusher_color(name: &str) -> [f32; 3] {
    let named = NAMED.iter().find(|(n, _)| *n == name).map(|(_, k)| *k);
    let numbered = || {
        let n: usize = name.strip_prefix("pusher ")?.parse().ok()?;
        n.checked_sub(1)
    };
    let slot = named.or_else(numbered).unwrap_or_else(|| hashed_slot(name));
    PALETTE[slot % PALETTE.len()]
}

/// A name's slot in [`PALETTE`] by FNV-1a: written out because it is five
/// lines and must never change between releases (a crate's default hasher
/// may).
fn hashed_slot(name: &str) -> usize {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in name.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    (h % PALETTE.len() as u64) as usize
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)] // a test's unwrap is its assertion; colours are exact constants
mod tests {
    use super::*;

    /// A gamma-encoded sRGB channel to linear light.
    fn lin(x: f32) -> f64 {
        let x = f64::from(x);
        if x <= 0.04045 {
            x / 12.92
        } else {
            ((x + 0.055) / 1.055).powf(2.4)
        }
    }

    /// sRGB (gamma-encoded) to CIELAB (D65), for colour differences.
    fn lab(c: [f32; 3]) -> [f64; 3] {
        let [r, g, b] = c.map(lin);
        let x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
        let y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
        let z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
        let f = |t: f64| {
            if t > 0.008856 {
                t.cbrt()
            } else {
                7.787 * t + 16.0 / 116.0
            }
        };
        [116.0 * f(y) - 16.0, 500.0 * (f(x) - f(y)), 200.0 * (f(y) - f(z))]
    }

    fn delta_e(a: [f32; 3], b: [f32; 3]) -> f64 {
        let (a, b) = (lab(a), lab(b));
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
    }

    /// What a deuteranope sees (Machado, Oliveira & Fernandes 2009,
    /// severity 1, applied to linear RGB), gamma-encoded again.
    fn deuteranopia(c: [f32; 3]) -> [f32; 3] {
        simulate(
            c,
            [
                [0.367322, 0.860646, -0.227968],
                [0.280085, 0.672501, 0.047413],
                [-0.011820, 0.042940, 0.968881],
            ],
        )
    }

    /// What a protanope sees (the same paper's matrix).
    fn protanopia(c: [f32; 3]) -> [f32; 3] {
        simulate(
            c,
            [
                [0.152286, 1.052583, -0.204868],
                [0.114503, 0.786281, 0.099216],
                [-0.003882, -0.048116, 1.051998],
            ],
        )
    }

    fn simulate(c: [f32; 3], m: [[f64; 3]; 3]) -> [f32; 3] {
        let enc = |x: f64| {
            let x = x.clamp(0.0, 1.0);
            (if x <= 0.0031308 {
                12.92 * x
            } else {
                1.055 * x.powf(1.0 / 2.4) - 0.055
            }) as f32
        };
        let l = c.map(lin);
        [0, 1, 2].map(|r| enc(m[r][0] * l[0] + m[r][1] * l[1] + m[r][2] * l[2]))
    }

    /// A colour is purple when blue and red both clearly exceed green.
    fn is_purple(c: [f32; 3]) -> bool {
        c[0] > c[1] + 0.15 && c[2] > c[1] + 0.15
    }

    #[test]
    fn no_pusher_colour_is_purple_or_near_the_ambiguous_purple() {
        for c in PALETTE {
            assert!(!is_purple(c), "{c:?}");
            assert!(
                delta_e(c, AMBIGUOUS) > 30.0,
                "{c:?}: ΔE {}",
                delta_e(c, AMBIGUOUS)
            );
            for f in [deuteranopia as fn([f32; 3]) -> [f32; 3], protanopia] {
                let d = delta_e(f(c), f(AMBIGUOUS));
                assert!(d > 25.0, "{c:?} against the purple, red-green blind: ΔE {d}");
            }
        }
        assert!(is_purple(AMBIGUOUS));
        // Any name, the editor's `pusher N` too, lands in the palette.
        for n in 1..200 {
            let c = pusher_color(&format!("pusher {n}"));
            assert!(PALETTE.contains(&c) && !is_purple(c), "pusher {n}");
        }
    }

    #[test]
    fn a_colour_is_a_function_of_the_name_alone() {
        assert_eq!(pusher_color("left"), PALETTE[0]);
        assert_eq!(pusher_color("right"), PALETTE[1]);
        assert_eq!(pusher_color("bottom"), PALETTE[2]);
        // FNV-1a pinned: the same slot on every platform and release.
        assert_eq!(hashed_slot(""), (0xcbf2_9ce4_8422_2325_u64 % 6) as usize);
        assert_eq!(pusher_color("pusher 4"), PALETTE[3]);
        assert_eq!(pusher_color("pusher 7"), PALETTE[0]);
        assert_eq!(pusher_color("front"), pusher_color("front"));
        assert!(PALETTE.contains(&pusher_color("pusher x")));
        let names = ["left", "right", "bottom", "pusher 4"];
        let before: Vec<_> = names.iter().map(|n| pusher_color(n)).collect();
        let reordered: Vec<_> = names.iter().rev().map(|n| pusher_color(n)).collect();
        assert_eq!(before, reordered.into_iter().rev().collect::<Vec<_>>());
    }

    #[test]
    fn the_palette_is_told_apart_with_normal_sight_and_with_red_green_blindness() {
        for (i, a) in PALETTE.iter().enumerate() {
            for b in &PALETTE[i + 1..] {
                assert!(delta_e(*a, *b) > 20.0, "{a:?} {b:?}: ΔE {}", delta_e(*a, *b));
                for (sight, f) in [
                    ("deuteranopia", deuteranopia as fn([f32; 3]) -> [f32; 3]),
                    ("protanopia", protanopia),
                ] {
                    let d = delta_e(f(*a), f(*b));
                    assert!(d > 8.0, "{sight}: {a:?} {b:?}: ΔE {d}");
                }
            }
        }
    }

    #[test]
    fn the_pushers_of_every_shipped_scenario_have_distinct_colours() {
        let dir = format!("{}/../assets/scenarios", env!("CARGO_MANIFEST_DIR"));
        let mut files = 0;
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_none_or(|e| e != "toml") {
                continue;
            }
            let s = crate::Scenario::load(&path).unwrap();
            let colours: Vec<_> = s.pushers.iter().map(|p| pusher_color(&p.name)).collect();
            for (i, c) in colours.iter().enumerate() {
                assert!(
                    !colours[..i].contains(c),
                    "{}: {} shares a colour",
                    path.display(),
                    s.pushers[i].name
                );
            }
            files += 1;
        }
        assert!(files >= 7, "{files} files in {dir}");
    }
}
