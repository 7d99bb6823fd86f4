//! The links between the documentation's pages, and the repository as a
//! whole: every relative link of the README, ARCHITECTURE, `docs/` and
//! `python/README.md` leads to a file in the repository and, with a
//! `#anchor`, to a heading of it; and no file points outside the repository,
//! so a clone stands on its own.

use super::pages::{anchors, links, markdown_below};
use crate::read;
use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

#[test]
fn every_link_between_the_pages_leads_to_a_file_and_a_heading() {
    let root = Path::new(ROOT).canonicalize().unwrap();
    let mut pages = vec!["README.md".to_string(), "ARCHITECTURE.md".to_string()];
    pages.extend(markdown_below(&root, "docs"));
    pages.push("python/README.md".to_string());
    let mut broken = Vec::new();
    for page in &pages {
        let text = read(page);
        let here = Path::new(page).parent().unwrap();
        for (line, target) in links(&text) {
            if target.starts_with("https://") || target.starts_with("http://") {
                continue;
            }
            let (file, anchor) = target.split_once('#').unwrap_or((&target, ""));
            let rel = if file.is_empty() {
                PathBuf::from(page)
            } else {
                here.join(file)
            };
            let rel_name = normalise(&rel);
            let path = root.join(&rel_name);
            if !path.exists() {
                broken.push(format!("{page} line {line}: {target}: no such file"));
                continue;
            }
            if !path.canonicalize().unwrap().starts_with(&root) {
                broken.push(format!("{page} line {line}: {target}: outside the repository"));
                continue;
            }
            if !anchor.is_empty()
                && !anchors(&std::fs::read_to_string(&path).unwrap())
                    .iter()
                    .any(|a| a == anchor)
            {
                broken.push(format!(
                    "{page} line {line}: {target}: {rel_name} has no heading #{anchor}"
                ));
            }
        }
    }
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
}

/// `docs/../python/README.md` as `python/README.md` (`..` and `.` resolved
/// by name, so a missing file still has a name to report).
fn normalise(p: &Path) -> String {
    let mut parts: Vec<String> = Vec::new();
    for c in p.components() {
        match c {
            std::path::Component::ParentDir => {
                parts.pop();
            }
            std::path::Component::Normal(s) => parts.push(s.to_string_lossy().to_string()),
            _ => {}
        }
    }
    parts.join("/")
}

#[test]
fn no_file_points_outside_the_repository() {
    // Built from parts so that this file does not match itself.
    let outside = ["..", "/shared"].concat();
    let mut offenders = Vec::new();
    let mut stack = vec![PathBuf::from(ROOT)];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            let name = path.file_name().unwrap().to_string_lossy().to_string();
            if path.is_dir() {
                if !["target", ".git", "node_modules", "dist", ".venv"].contains(&name.as_str()) {
                    stack.push(path);
                }
            } else if let Ok(text) = std::fs::read_to_string(&path)
                && text.contains(&outside)
            {
                offenders.push(path.display().to_string());
            }
        }
    }
    assert!(
        offenders.is_empty(),
        "these files point outside the repository: {offenders:?}"
    );
}
