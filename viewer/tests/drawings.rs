//! A CAD drawing dropped or opened on the viewer (issue 26, item 9): its one
//! closed outline becomes a new, unsaved scenario as `mcone import` makes
//! it, proposed to be saved under the drawing's name, never over the
//! drawing; a drawing the core cannot read gets the core's reason.
#![allow(clippy::unwrap_used, missing_docs)]

mod common;

use common::harness_at;
use std::path::Path;

fn fixture(name: &str) -> Vec<u8> {
    std::fs::read(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../tests/fixtures/import")
            .join(name),
    )
    .unwrap()
}

#[test]
fn a_dropped_svg_becomes_a_new_scenario_around_its_outline() {
    let mut h = harness_at([1500.0, 900.0]);
    let bytes = fixture("inkscape-l-bracket.svg");
    h.state_mut()
        .open_bytes("/some/cad/inkscape-l-bracket.svg".into(), Ok(bytes.clone()));
    h.run();
    assert_eq!(h.state().error(), None);
    let doc = &h.state().doc.settings;
    assert_eq!(doc.source, "inkscape-l-bracket.toml");
    // The same outline and skeleton `mcone import` writes.
    let sk = motioncone_core::import::skeleton_from_drawing(
        "inkscape-l-bracket.svg",
        &bytes,
        None,
        motioncone_core::import::DEFAULT_TOLERANCE_MM,
    )
    .unwrap();
    assert_eq!(doc.file.object.polygon, sk.file.object.polygon);
    assert_eq!(doc.file.pusher.len(), 3);
    assert!(h.state().model().is_some(), "its cones are drawn");
    assert!(h.state().unsaved(), "a drawing's scenario is in no file yet");
    let status = h.state().status().unwrap();
    assert!(status.contains("placeholders"), "{status}");
    let proposed = h.state().origins_proposal(Path::new("/tmp"));
    assert_eq!(proposed, Path::new("/tmp/inkscape-l-bracket.toml"));
}

#[test]
fn a_drawing_with_no_closed_outline_says_why() {
    let mut h = harness_at([1500.0, 900.0]);
    let before = h.state().doc.settings.clone();
    h.state_mut()
        .open_bytes("open-path.svg".into(), Ok(fixture("open-path.svg")));
    h.run();
    let e = h.state().error().unwrap();
    assert!(e.starts_with("open-path.svg: no closed outline"), "{e}");
    assert_eq!(h.state().doc.settings, before, "the document shown is kept");
}
