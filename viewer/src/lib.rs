//! The motioncone viewer: an eframe app that shows a scenario's motion cones
//! in 3D twist space, the wrench-space construction behind them, the grasp in
//! 2D, and animated regrasp plans.
//!
//! Data flows one way: every number comes from `motioncone_core` (through
//! [`model::Model`]); this crate only turns those numbers into pictures and
//! controls. The same [`ViewerApp`] runs on the desktop and, through the `web`
//! crate, in the browser.

pub mod app;
pub mod assets;
pub mod command;
pub mod document;
pub mod edit;
pub mod export;
pub mod files;
pub mod focus;
pub mod fonts;
pub mod link;
pub mod link_toml;
pub mod model;
pub mod origin;
pub mod playback;
pub mod region;
pub mod render;
pub mod scenes;
pub mod spots;
pub mod tables;
pub mod timing;
pub mod tour;
pub mod ui;
pub mod verdict;

pub use app::ViewerApp;

#[cfg(test)]
mod tests {
    /// The string literals of Rust source `src` (comments skipped).
    fn literals(src: &str) -> Vec<String> {
        let (mut out, mut cur) = (Vec::new(), None::<String>);
        let mut chars = src.chars().peekable();
        while let Some(c) = chars.next() {
            match (&mut cur, c) {
                (Some(s), '\\') => {
                    if let Some(n) = chars.next() {
                        s.push('\\');
                        s.push(n);
                    }
                }
                (Some(_), '"') => out.extend(cur.take()),
                (Some(s), c) => s.push(c),
                (None, '/') if chars.peek() == Some(&'/') => {
                    for n in chars.by_ref() {
                        if n == '\n' {
                            break;
                        }
                    }
                }
                // A character literal such as '"' is not a string.
                (None, '\'') if chars.peek() == Some(&'"') => {
                    chars.next();
                }
                (None, '"') => cur = Some(String::new()),
                (None, _) => {}
            }
        }
        out
    }

    /// What a newcomer reads must say the thing itself, not send them to a
    /// figure or theorem of a paper they may never have read.
    #[test]
    fn on_screen_text_cites_no_figure_theorem_or_paper() {
        let sources = [
            ("app/mod.rs", include_str!("app/mod.rs")),
            ("app/plan_tab.rs", include_str!("app/plan_tab.rs")),
            ("ui/object_controls.rs", include_str!("ui/object_controls.rs")),
            ("verdict.rs", include_str!("verdict.rs")),
            ("app/links.rs", include_str!("app/links.rs")),
            ("ui/share.rs", include_str!("ui/share.rs")),
            ("ui/keys.rs", include_str!("ui/keys.rs")),
            ("tour.rs", include_str!("tour.rs")),
            ("ui/controls.rs", include_str!("ui/controls.rs")),
            ("ui/bend_view.rs", include_str!("ui/bend_view.rs")),
            ("ui/glossary.rs", include_str!("ui/glossary.rs")),
            ("ui/grasp_view.rs", include_str!("ui/grasp_view.rs")),
            ("ui/plan_explain.rs", include_str!("ui/plan_explain.rs")),
            ("ui/plan_view.rs", include_str!("ui/plan_view.rs")),
            ("ui/side_panel.rs", include_str!("ui/side_panel.rs")),
            ("ui/slice_view.rs", include_str!("ui/slice_view.rs")),
            ("ui/top_bar.rs", include_str!("ui/top_bar.rs")),
            ("ui/twist_view.rs", include_str!("ui/twist_view.rs")),
            ("ui/validation_view.rs", include_str!("ui/validation_view.rs")),
            ("ui/view3d.rs", include_str!("ui/view3d.rs")),
            ("ui/wrench_view.rs", include_str!("ui/wrench_view.rs")),
        ];
        let mut seen = 0;
        for (file, src) in sources {
            for text in literals(src) {
                seen += 1;
                for banned in ["Fig.", "Figs.", "Theorem", "paper"] {
                    assert!(!text.contains(banned), "{file}: {text:?} cites {banned}");
                }
            }
        }
        assert!(seen > 100, "the scanner found only {seen} strings");
        // The scanner itself: comments skipped, escapes kept, continuation lines joined.
        assert_eq!(
            literals("// \"no\"\nlet a = \"one \\\" two\"; let b = '\"'; f(\"x \\\n y\");"),
            vec!["one \\\" two".to_string(), "x \\\n y".to_string()]
        );
    }
}
