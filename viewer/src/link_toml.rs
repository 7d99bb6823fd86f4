//! A whole scenario in a link: the `toml=` key of [`crate::link`].
//!
//! A shipped scenario travels by name (`scenario=t-shape-regrasp`) with the
//! keys that carry what the controls change (grip, frictions, mass, patch,
//! gravity, uncertainty). Anything else — a file of the user's, a shipped one
//! whose outline, pushers or task were edited — travels as its TOML
//! (`ScenarioFile::to_toml`, DESIGN §5.9), compressed with raw DEFLATE
//! (`miniz_oxide`) and written in base64url without padding (`base64`), so
//! it needs no escaping in a URL fragment nor in a shell's quotes.
//!
//! A link is untrusted input: [`decode`] stops inflating at
//! [`MAX_INFLATED`] bytes, so a small link that inflates to megabytes (a
//! DEFLATE bomb) costs a few milliseconds and is refused; what it inflates
//! to is then checked like any file (`Settings::from_toml`: the vertex cap
//! and every other rule of the format).

use crate::assets::SCENARIOS;
use crate::model::Settings;
use crate::tables::stem;
use base64::Engine as _;
use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use motioncone_core::scenario::ScenarioFile;
use std::sync::OnceLock;

/// The most a `toml=` may inflate to (bytes): 64 KiB, some 2500 outline
/// vertices, where the T is 1.4 KiB. Validating more could hold a phone's
/// tab for seconds.
pub const MAX_INFLATED: usize = 64 * 1024;

/// DEFLATE level: the best (9) costs a few tens of microseconds on a
/// scenario's kilobyte and gives the shortest link.
const LEVEL: u8 = 9;

/// `text` as a `toml=` value. The browser writes its link every frame
/// (`share::sync_fragment`) while a scenario's text rarely changes, so the
/// last text's value is kept rather than deflated again.
pub fn encode(text: &str) -> String {
    thread_local! {
        static LAST: std::cell::RefCell<(String, String)> = const {
            std::cell::RefCell::new((String::new(), String::new()))
        };
    }
    LAST.with_borrow_mut(|(last, value)| {
        if last != text || value.is_empty() {
            *value = URL_SAFE_NO_PAD.encode(miniz_oxide::deflate::compress_to_vec(text.as_bytes(), LEVEL));
            text.clone_into(last);
        }
        value.clone()
    })
}

/// The TOML text of a `toml=` value, or why there is none (a sentence
/// without the key: the caller names it).
pub fn decode(value: &str) -> Result<String, String> {
    let packed = URL_SAFE_NO_PAD
        .decode(value.trim())
        .map_err(|e| format!("not base64url ({e})"))?;
    let bytes = miniz_oxide::inflate::decompress_to_vec_with_limit(&packed, MAX_INFLATED).map_err(|e| {
        if e.status == miniz_oxide::inflate::TINFLStatus::HasMoreOutput {
            format!(
                "inflates to more than {} KiB, the most a link may carry",
                MAX_INFLATED / 1024
            )
        } else {
            format!("not raw DEFLATE data ({:?})", e.status)
        }
    })?;
    String::from_utf8(bytes).map_err(|e| {
        format!(
            "not a text file (byte {} is not UTF-8)",
            e.utf8_error().valid_up_to()
        )
    })
}

/// The shipped files as read, by stem (parsed once).
fn shipped() -> &'static [(&'static str, ScenarioFile)] {
    static FILES: OnceLock<Vec<(&'static str, ScenarioFile)>> = OnceLock::new();
    FILES.get_or_init(|| {
        SCENARIOS
            .iter()
            .filter_map(|(n, t)| Some((stem(n), toml::from_str(t).ok()?)))
            .collect()
    })
}

/// `f` without what the link's other keys carry: the frictions, the mass,
/// the patch radius, the grip and finger count (a plane's, `set_plane`),
/// the gravity's plane and angle, and the uncertainty box.
fn without_keyed(f: &ScenarioFile) -> ScenarioFile {
    let mut f = f.clone();
    f.object.mass = 0.0;
    f.grasp.friction = 0.0;
    f.grasp.patch_radius = 0.0;
    (f.grasp.force, f.grasp.fingers) = (None, None);
    for p in &mut f.pusher {
        p.friction = 0.0;
    }
    if let Some(g) = &mut f.gravity {
        (g.plane, g.angle) = (None, None);
    }
    if f.gravity
        .as_ref()
        .is_some_and(|g| g.g.is_none() && g.direction.is_none())
    {
        f.gravity = None;
    }
    f.uncertainty = None;
    f
}

/// The stem of the shipped scenario `settings` can be named by: the file
/// is that one but for what the link's other keys carry. `None`: the link
/// must carry the file itself.
pub fn shipped_name(settings: &Settings) -> Option<&'static str> {
    let name = stem(&settings.source);
    let (stem, file) = shipped().iter().find(|(s, _)| *s == name)?;
    (without_keyed(file) == without_keyed(&settings.file)).then_some(*stem)
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)] // exact values are the point here
mod tests {
    use super::*;

    use crate::model::t_shape as t;

    #[test]
    fn a_scenario_survives_the_trip() {
        for (name, text) in SCENARIOS {
            let s = Settings::from_toml(text, name).expect("loads");
            let toml = s.to_file().to_toml();
            let back = decode(&encode(&toml)).expect("decodes");
            assert_eq!(back, toml, "{name}");
            let value = encode(&toml);
            assert!(
                value
                    .bytes()
                    .all(|b| b.is_ascii_alphanumeric() || b == b'-' || b == b'_'),
                "{name}: URL-safe, no padding"
            );
        }
    }

    #[test]
    fn the_t_fits_well_under_2000_characters() {
        let n = encode(&t().to_file().to_toml()).len();
        assert!(n < 1000, "the T's toml= is {n} characters");
    }

    #[test]
    fn a_bomb_is_stopped_at_the_cap() {
        // 64 MB of one byte deflates to some 64 kB.
        let bomb = miniz_oxide::deflate::compress_to_vec(&vec![b'#'; 64 << 20], 9);
        let value = URL_SAFE_NO_PAD.encode(&bomb);
        assert!(value.len() < 100_000, "{}", value.len());
        let e = decode(&value).expect_err("refused");
        assert!(e.contains("more than 64 KiB"), "{e}");
    }

    #[test]
    fn bad_values_say_what_is_wrong() {
        assert!(
            decode("a b!")
                .expect_err("not base64")
                .starts_with("not base64url")
        );
        assert!(
            decode("AAAA")
                .expect_err("not deflate")
                .starts_with("not raw DEFLATE")
        );
        let bytes = URL_SAFE_NO_PAD.encode(miniz_oxide::deflate::compress_to_vec(&[b'a', 0xff, b'b'], 9));
        assert_eq!(
            decode(&bytes).expect_err("binary"),
            "not a text file (byte 1 is not UTF-8)"
        );
    }

    #[test]
    fn slider_edits_keep_the_name_and_shape_edits_need_the_file() {
        let mut s = t();
        assert_eq!(shipped_name(&s), Some("t-shape-regrasp"));
        s.grip = 7.0;
        s.file.object.mass = 40.0;
        s.file.pusher[1].friction = 0.123;
        crate::ui::controls::set_plane(&mut s, "tilted");
        crate::ui::controls::set_uncertainty(&mut s, 0.1, 0.1, 0.0);
        assert_eq!(shipped_name(&s), Some("t-shape-regrasp"), "the keys carry these");
        s.file.pusher[0].at = s.file.pusher[0].at.map(|[x, z]| [x + 1.0, z]);
        s.file.pusher[0].a = s.file.pusher[0].a.map(|[x, z]| [x + 1.0, z]);
        assert_eq!(shipped_name(&s), None, "a moved pusher needs the file");
        let mut mine = t();
        mine.source = "mine.toml".into();
        assert_eq!(shipped_name(&mine), None, "not a shipped name");
    }
}
