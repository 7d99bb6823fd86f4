//! Where each document came from and where it saves, so that no save loses
//! a user's work: which file on disk a scenario was read from (if any), its
//! text as read or last saved (a save writes the edit over it and keeps the
//! comments, `motioncone_core::scenario::update_toml`), the file as it was
//! then (so the window can say there are unsaved edits), and the name a save
//! proposes — the file itself for a file opened from disk, a new name for
//! everything else (a shipped scenario, a link, a template), never a
//! shipped one.
//!
//! Documents are keyed by their `Settings::source`, which the undo history
//! carries, so Undo back to an earlier document finds its origin again.

use crate::assets::SCENARIOS;
use crate::model::Settings;
use crate::tables::stem;
use motioncone_core::scenario::ScenarioFile;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Where one document came from.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Origin {
    /// The file on disk it was read from or last saved to.
    pub path: Option<PathBuf>,
    /// Its text as read or last saved: a save writes the edit over it.
    pub text: Option<String>,
    /// The file as read or last saved; `None` for a document never saved
    /// (a template), which is unsaved until it is.
    pub saved: Option<ScenarioFile>,
}

/// The origins of the documents of this session, by source.
#[derive(Debug, Clone, Default)]
pub struct Origins(HashMap<String, Origin>);

impl Origins {
    /// Scenario `text` arrived as `source` (a shipped file, a file opened
    /// from `path`, a link) and was loaded as `settings`.
    pub fn arrived(&mut self, source: &str, text: &str, path: Option<PathBuf>, settings: &Settings) {
        self.0.insert(
            source.to_string(),
            Origin {
                path,
                text: Some(text.to_string()),
                saved: Some(settings.to_file()),
            },
        );
    }

    /// Document `source` was saved to `path` as `text`, holding `file`.
    pub fn saved(&mut self, source: &str, path: &Path, text: String, file: ScenarioFile) {
        self.0.insert(
            source.to_string(),
            Origin {
                path: Some(path.to_path_buf()),
                text: Some(text),
                saved: Some(file),
            },
        );
    }

    /// Document `source` holds nothing any file does (a drawing's new
    /// scenario): unsaved until it is saved.
    pub fn unsave(&mut self, source: &str) {
        if let Some(o) = self.0.get_mut(source) {
            o.saved = None;
        }
    }

    /// The origin of document `source`, if it has one.
    pub fn get(&self, source: &str) -> Option<&Origin> {
        self.0.get(source)
    }

    /// Whether `settings` hold edits not in any file: they differ from the
    /// file as read or last saved, or were never saved.
    pub fn unsaved(&self, settings: &Settings) -> bool {
        self.get(&settings.source)
            .and_then(|o| o.saved.as_ref())
            .is_none_or(|f| !settings.writes(f))
    }

    /// The path a save of `settings` proposes, in `dir` (the working
    /// directory) unless the document has a file of its own: that file for
    /// a file read from disk; else a name of its own, never a shipped
    /// scenario's, and none that exists in `dir` (`-2`, `-3`, … added).
    pub fn proposal(&self, settings: &Settings, dir: &Path) -> PathBuf {
        if let Some(path) = self.get(&settings.source).and_then(|o| o.path.clone()) {
            return path;
        }
        let base = new_name(settings);
        (1..)
            .map(|k| {
                let name = if k == 1 {
                    format!("{base}.toml")
                } else {
                    format!("{base}-{k}.toml")
                };
                dir.join(name)
            })
            .find(|p| !p.exists())
            .unwrap_or_else(|| dir.join(format!("{base}.toml")))
    }

    /// What messages call document `settings`: its file's name, else its source.
    pub fn name(&self, settings: &Settings) -> String {
        self.get(&settings.source)
            .and_then(|o| o.path.as_deref())
            .and_then(Path::file_name)
            .map_or_else(|| settings.source.clone(), |n| n.to_string_lossy().into_owned())
    }

    /// What the window's title calls document `settings`: its name, with a
    /// mark while it has unsaved edits.
    pub fn title(&self, settings: &Settings) -> String {
        let name = self.name(settings);
        if self.unsaved(settings) {
            format!("motioncone — {name} • unsaved edits")
        } else {
            format!("motioncone — {name}")
        }
    }
}

/// The stem of a new file for `settings` (no file of its own): its source's
/// stem, with `-edited` after a shipped scenario's; a scenario carried by a
/// link is named after its object.
fn new_name(settings: &Settings) -> String {
    let s = stem(&settings.source);
    if s == crate::tables::LINK_FILE || s.is_empty() {
        let object = slug(&settings.file.object.name);
        return if object.is_empty() {
            "scenario".into()
        } else {
            object
        };
    }
    if SCENARIOS.iter().any(|(n, _)| stem(n) == s) {
        return format!("{s}-edited");
    }
    s.to_string()
}

/// `name` as a file stem: lower case letters and digits, runs of anything
/// else one `-`.
pub fn slug(name: &str) -> String {
    let mut out = String::new();
    for c in name.chars() {
        if c.is_ascii_alphanumeric() {
            out.push(c.to_ascii_lowercase());
        } else if !out.ends_with('-') && !out.is_empty() {
            out.push('-');
        }
    }
    out.trim_end_matches('-').to_string()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn settings(k: usize) -> Settings {
        let (name, text) = SCENARIOS[k];
        Settings::from_toml(text, name).unwrap()
    }

    fn temp_dir(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("mcone-origin-{tag}-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn a_shipped_scenario_proposes_a_new_name_and_skips_files_that_exist() {
        let dir = temp_dir("shipped");
        let s = settings(0);
        let mut o = Origins::default();
        o.arrived(&s.source, SCENARIOS[0].1, None, &s);
        assert_eq!(o.proposal(&s, &dir), dir.join("t-shape-regrasp-edited.toml"));
        std::fs::write(dir.join("t-shape-regrasp-edited.toml"), "x").unwrap();
        assert_eq!(o.proposal(&s, &dir), dir.join("t-shape-regrasp-edited-2.toml"));
        for (name, _) in SCENARIOS {
            let p = o.proposal(&s, &dir);
            assert_ne!(p.file_name().unwrap().to_str().unwrap(), *name);
        }
    }

    #[test]
    fn a_file_from_disk_proposes_itself_and_tracks_its_edits() {
        let s = settings(0);
        let mut o = Origins::default();
        let path = PathBuf::from("/some/where/l-bracket.toml");
        let mut opened = s.clone();
        opened.source = path.display().to_string();
        o.arrived(&opened.source, SCENARIOS[0].1, Some(path.clone()), &opened);
        assert_eq!(o.proposal(&opened, Path::new("/tmp")), path);
        assert!(!o.unsaved(&opened));
        assert_eq!(o.title(&opened), "motioncone — l-bracket.toml");
        let mut edited = opened.clone();
        edited.grip = 9.0;
        assert!(o.unsaved(&edited));
        assert_eq!(o.title(&edited), "motioncone — l-bracket.toml • unsaved edits");
        // The probe and the pose are no edit of the file.
        let mut probed = opened.clone();
        probed.probe = [1.0, 2.0, 3.0];
        assert!(!o.unsaved(&probed));
        o.saved(&edited.source, &path, "text".into(), edited.to_file());
        assert!(!o.unsaved(&edited));
        assert!(o.unsaved(&opened), "the file on disk now holds the edit");
    }

    #[test]
    fn a_template_and_a_link_are_unsaved_and_named_for_what_they_are() {
        let dir = temp_dir("new");
        let o = Origins::default();
        let mut t = settings(0);
        t.source = "u-shape.toml".into();
        assert!(o.unsaved(&t), "never saved");
        assert_eq!(o.proposal(&t, &dir), dir.join("u-shape.toml"));
        let mut l = settings(0);
        l.source = crate::tables::LINK_FILE.into();
        l.file.object.name = "L bracket (Al)".into();
        assert_eq!(o.proposal(&l, &dir), dir.join("l-bracket-al.toml"));
    }
}
