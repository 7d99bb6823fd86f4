//! Tables the link, the controls, the tour and the files all read, kept
//! below every one of them so that none imports another for a name: the
//! gravity planes, the tour's length, a scenario's short name and the name
//! a scenario carried by a link goes by. (`link.rs` parses and writes
//! links; `ui::controls` draws the plane picker; `tour.rs` holds the steps.)

/// The four gravity settings, as the scenario file names them, each with
/// what supports the object there.
pub const PLANES: [(&str, &str); 4] = [
    (
        "vertical",
        "Held in a vertical plane: the fingers carry the whole weight.",
    ),
    (
        "tilted",
        "Held in a plane tilted from vertical: the fingers carry the weight's part in the plane.",
    ),
    (
        "horizontal",
        "Lying on a horizontal table: the table carries the weight; none acts in the plane.",
    ),
    (
        "inclined",
        "Lying on an inclined table: the weight pulls down the slope; the table presses and its friction \
         resists.",
    ),
];

/// The number of the guided tour's steps (`crate::tour::STEPS` has exactly
/// this many: its type says so), which a link's `tour` key is checked against.
pub const TOUR_STEPS: usize = 7;

/// The file name a scenario carried by a link goes by (in messages, the
/// picker, and *Save as TOML*'s suggestion).
pub const LINK_FILE: &str = "link";

/// The file stem of a scenario's source (`…/rect-regrasp.toml` → `rect-regrasp`).
pub fn stem(source: &str) -> &str {
    let name = source.rsplit(['/', '\\']).next().unwrap_or(source);
    name.strip_suffix(".toml").unwrap_or(name)
}
