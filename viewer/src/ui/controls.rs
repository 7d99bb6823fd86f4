//! The side panel's controls: every physical parameter, each with its unit
//! and a tooltip saying what it changes physically. Edits go into
//! [`Settings`]; the app re-validates them through the core, and a refused
//! edit is reverted with the reason shown right under its control. The
//! uncertainty sliders edit the file's `[uncertainty]` (DESIGN §5.8), so the
//! core validates the box as it validates every other field.

use super::twist_view::WARN;
use crate::model::Settings;
use egui::{DragValue, Rect, RichText, Slider};
use motioncone_core::ScenarioError;
use motioncone_core::scenario::UncertaintyFile;
use motioncone_core::scenario::file::GravityFile;
use motioncone_core::units::without_negative_zero;

/// The four gravity settings (`crate::tables`, which the link reads too).
pub use crate::tables::PLANES;

/// Grip forces the slider spans (N per finger), on a logarithmic scale.
pub const GRIP_RANGE: std::ops::RangeInclusive<f64> = 0.5..=60.0;
/// Newtons per point of drag on the fine grip control.
pub const FINE_GRIP_SPEED: f64 = 0.01;

/// A slider on its own line under its label, as wide as the panel (so one
/// point of travel is a small step and no label is cut off); the label names
/// it for screen readers and tests.
pub(super) fn slider(ui: &mut egui::Ui, text: &str, slider: Slider<'_>) -> egui::Response {
    let label = ui.label(text);
    ui.spacing_mut().slider_width = (ui.available_width() - 70.0).max(60.0);
    ui.add(slider).labelled_by(label.id)
}

/// An edit the core refused, and the control it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Refusal {
    /// The control that made the refused edit (its label), if a control did.
    pub control: Option<String>,
    /// The core's `file: field: reason`.
    pub error: ScenarioError,
}

/// Width of the refusal's callout (points).
const CALLOUT_WIDTH: f32 = 280.0;

/// Show why the edit made with control `control` was refused, in a callout
/// at the control: beside the panel where the window has room (over the
/// picture next to it), else just under the control. It floats, so the
/// panel never moves: the next drag lands on the control under the pointer,
/// and nothing below is pushed off the panel.
pub(super) fn refused(ui: &mut egui::Ui, refusal: Option<&Refusal>, control: &str) {
    let Some(r) = refusal.filter(|r| r.control.as_deref() == Some(control)) else {
        return;
    };
    // The control is the last thing laid out: its row ends at the cursor.
    let below = ui.cursor().top();
    let panel = ui.clip_rect();
    let screen = ui.ctx().content_rect();
    let beside = screen.right() - panel.right() >= CALLOUT_WIDTH + 12.0;
    let at = if beside {
        egui::pos2(panel.right() + 6.0, below - 2.0 * ui.spacing().interact_size.y)
    } else {
        egui::pos2(panel.left() + 4.0, below)
    };
    egui::Area::new(egui::Id::unique(("refused", control)))
        .order(egui::Order::Foreground)
        .fixed_pos(at)
        .show(ui.ctx(), |ui| {
            egui::Frame::popup(ui.style()).show(ui, |ui| {
                ui.set_max_width(if beside {
                    CALLOUT_WIDTH
                } else {
                    panel.width() - 16.0
                });
                ui.colored_label(
                    WARN,
                    format!(
                        "Refused, kept the last valid value: {}: {}",
                        r.error.field, r.error.reason
                    ),
                )
                .on_hover_text(r.error.to_string());
            });
        });
}

/// Track which control changed: `changed` is its response's verdict.
pub(super) fn note(edited: &mut Option<String>, control: &str, changed: bool) {
    if changed {
        *edited = Some(control.to_string());
    }
}

fn gravity(settings: &mut Settings) -> &mut GravityFile {
    settings.file.gravity.get_or_insert(GravityFile {
        g: None,
        direction: None,
        plane: None,
        angle: None,
    })
}

/// Half-widths the uncertainty sliders span (%): the core accepts up to 90 %.
pub const HALF_WIDTH_RANGE: std::ops::RangeInclusive<f64> = 0.0..=90.0;

/// The uncertainty sliders' labels, in file order (friction, grip, mass).
pub const UNCERTAINTY_CONTROLS: [&str; 3] = ["± friction", "± grip", "± mass"];

/// The file's `[uncertainty]`, created (all absent, i.e. 0) on first edit.
fn uncertainty(settings: &mut Settings) -> &mut UncertaintyFile {
    settings
        .file
        .uncertainty
        .get_or_insert_with(UncertaintyFile::default)
}

/// Set the box's half-widths (fractions, e.g. 0.15 for ±15 %) in the file's
/// `[uncertainty]`, as the sliders do; the core validates them on refresh.
pub fn set_uncertainty(s: &mut Settings, friction: f64, grip: f64, mass: f64) {
    let u = uncertainty(s);
    (u.friction, u.grip, u.mass) = (Some(friction), Some(grip), Some(mass));
}

/// The uncertainty group: one slider per half-width, in percent. The grip
/// slider is hidden on a table, where the core refuses a grip half-width.
fn uncertainty_sliders(
    ui: &mut egui::Ui,
    s: &mut Settings,
    refusal: Option<&Refusal>,
    on_table: bool,
    edited: &mut Option<String>,
) {
    ui.label(RichText::new("Uncertainty").strong()).on_hover_text(
        "A box of parameters the pushes must work for: each friction coefficient, the grip and the mass \
         anywhere within ± these fractions of their values. The robust cones (dark, inside the exact ones) \
         are the pushes that stick for every member of the box.",
    );
    let current = s.file.uncertainty.unwrap_or_default();
    let fields = [
        (
            UNCERTAINTY_CONTROLS[0],
            current.friction,
            "every friction coefficient: the fingers' (or the table's) and each pusher's, each on its own",
        ),
        (UNCERTAINTY_CONTROLS[1], current.grip, "the grip force per finger"),
        (UNCERTAINTY_CONTROLS[2], current.mass, "the object's mass"),
    ];
    for (k, (name, value, what)) in fields.into_iter().enumerate() {
        if k == 1 && on_table {
            continue;
        }
        let mut pct = value.unwrap_or(0.0) * 100.0;
        let changed = slider(ui, name, Slider::new(&mut pct, HALF_WIDTH_RANGE).suffix(" %"))
            .on_hover_text(format!("Relative half-width of {what}."))
            .changed();
        if changed {
            let u = uncertainty(s);
            let x = Some(pct / 100.0);
            match k {
                0 => u.friction = x,
                1 => u.grip = x,
                _ => u.mass = x,
            }
        }
        note(edited, name, changed);
        refused(ui, refusal, name);
    }
}

/// Switch the Fig. 3 setting to `plane` (a name of [`PLANES`]), keeping the
/// file valid: a table presses with the weight through one support contact,
/// so it has no grip force; fingers get the viewer's grip back.
pub fn set_plane(s: &mut Settings, plane: &str) {
    let table = matches!(plane, "horizontal" | "inclined");
    let angled = matches!(plane, "tilted" | "inclined");
    let grip = s.grip;
    let gf = gravity(s);
    gf.angle = angled.then(|| gf.angle.unwrap_or(30.0));
    gf.plane = Some(plane.to_string());
    // A table has no grip to be uncertain about: the core refuses a grip
    // half-width there, so it goes with the grip force.
    if table && let Some(u) = s.file.uncertainty.as_mut() {
        u.grip = None;
    }
    let g = &mut s.file.grasp;
    (g.force, g.fingers) = if table {
        (None, Some(1))
    } else {
        (Some(grip), Some(2))
    };
}

/// Draw the physical controls; the label of the control that changed, if
/// one did. `refusal` is the last refused edit, shown under the control it
/// came from; `table_force` is what the table presses with (N) when the
/// object lies on one.
pub fn physics(
    ui: &mut egui::Ui,
    s: &mut Settings,
    refusal: Option<&Refusal>,
    table_force: Option<f64>,
) -> Option<String> {
    let mut edited = None;
    let plane = s
        .file
        .gravity
        .as_ref()
        .and_then(|g| g.plane.clone())
        .unwrap_or_else(|| "vertical".into());
    let on_table = matches!(plane.as_str(), "horizontal" | "inclined");

    ui.label(RichText::new("Grasp").strong());
    // On a table there is no grip force to show: a greyed-out slider would
    // still claim one. The grip is kept for when fingers hold it again.
    if !on_table {
        // The tour's frame goes round the slider and its label.
        let label_top = ui.cursor().top();
        let grip = slider(
            ui,
            "grip force",
            Slider::new(&mut s.grip, GRIP_RANGE)
                .logarithmic(true)
                .suffix(" N"),
        )
        .on_hover_text(
            "Normal force of each finger. More grip grows the limit surface, so the fingers resist more \
                 sliding and the weight matters less: each cone tends to its gravity-free cone. Pushes that \
                 need the weight's help stop sticking as the grip grows; each row's grip interval says which.",
        );
        let framed = Rect::from_min_max(egui::pos2(grip.rect.left(), label_top), grip.rect.max);
        crate::spots::mark(ui, crate::spots::Spot::Grip, framed);
        let changed = grip.changed();
        note(&mut edited, "grip force", changed);
        ui.horizontal(|ui| {
            let label = ui.label("fine grip:");
            let changed = ui
                .add(
                    DragValue::new(&mut s.grip)
                        .speed(FINE_GRIP_SPEED)
                        .range(GRIP_RANGE)
                        .fixed_decimals(2)
                        .suffix(" N"),
                )
                .labelled_by(label.id)
                .on_hover_text("Drag for 0.01 N steps, or click and type a grip force.")
                .changed();
            note(&mut edited, "grip force", changed);
        });
    }
    if let Some(f) = table_force.filter(|_| on_table) {
        ui.label(format!(
            "On a table nothing grips the object: the table presses with {f:.2} N (from its weight)."
        ));
    }
    refused(ui, refusal, "grip force");
    let g = &mut s.file.grasp;
    // On a table the same coefficient is the table's friction.
    let friction = if on_table {
        "table friction μ"
    } else {
        "finger friction μc"
    };
    let changed = slider(ui, friction, Slider::new(&mut g.friction, 0.05..=1.5))
        .on_hover_text(
            "Coulomb friction between the fingers (or the table) and the object: scales the limit surface \
             like the grip force.",
        )
        .changed();
    note(&mut edited, friction, changed);
    refused(ui, refusal, friction);
    let changed = slider(
        ui,
        "patch radius",
        Slider::new(&mut g.patch_radius, 0.5..=15.0).suffix(" mm"),
    )
    .on_hover_text(
        "Radius of each finger's contact patch: a larger patch resists turning more (the limit \
             surface's moment axis grows), so pushes slide the object rather than turn it. The patch must \
             fit on the object.",
    )
    .changed();
    note(&mut edited, "patch radius", changed);
    refused(ui, refusal, "patch radius");
    let changed = slider(
        ui,
        "mass",
        Slider::new(&mut s.file.object.mass, 1.0..=1000.0)
            .logarithmic(true)
            .suffix(" g"),
    )
    .on_hover_text("The object's mass: its weight shifts the pusher's cone and can make the grasp slip.")
    .changed();
    note(&mut edited, "mass", changed);
    refused(ui, refusal, "mass");

    if let Some(c) = super::object_controls::pushers(ui, s, refusal) {
        edited = Some(c);
    }

    uncertainty_sliders(ui, s, refusal, on_table, &mut edited);

    ui.label(RichText::new("Gravity").strong());
    let mut new_plane = plane.clone();
    let picker = egui::ComboBox::from_label("plane")
        .selected_text(new_plane.clone())
        .show_ui(ui, |ui| {
            for (name, tip) in PLANES {
                ui.selectable_value(&mut new_plane, name.to_string(), name)
                    .on_hover_text(tip);
            }
        })
        .response
        .on_hover_text(
            "Where the object's weight goes: held in the fingers in a vertical or tilted plane, or lying on \
             a flat or inclined table.",
        );
    crate::spots::mark(ui, crate::spots::Spot::Plane, picker.rect);
    if new_plane != plane {
        set_plane(s, &new_plane);
        edited = Some("plane".into());
    }
    refused(ui, refusal, "plane");
    if let Some((_, what)) = PLANES.iter().find(|(n, _)| *n == plane) {
        ui.label(*what);
    }
    if let Some(angle) = gravity(s).angle.as_mut() {
        let changed = slider(ui, "plane angle", Slider::new(angle, 0.0..=90.0).suffix("°"))
            .on_hover_text("Tilt from vertical (tilted) or incline from horizontal (inclined).")
            .changed();
        note(&mut edited, "plane angle", changed);
    }
    refused(ui, refusal, "plane angle");
    edited
}

/// The configuration in the grasp; true when it changed.
pub fn pose(ui: &mut egui::Ui, s: &mut Settings, start: [f64; 3], goal: [f64; 3]) -> bool {
    let mut changed = false;
    ui.label(RichText::new("Configuration q").strong()).on_hover_text(
        "Where the object sits in the grasp, relative to the start: X, Z of the grasp point and θ.",
    );
    ui.horizontal(|ui| {
        for (v, unit) in s.pose.iter_mut().zip([" mm X", " mm Z", "° θ"]) {
            let shown = |v: f64, d: std::ops::RangeInclusive<usize>| {
                without_negative_zero(egui::emath::format_with_decimals_in_range(v, d))
            };
            changed |= ui
                .add(DragValue::new(v).speed(0.2).suffix(unit).custom_formatter(shown))
                .changed();
        }
    });
    ui.horizontal(|ui| {
        for (name, q) in [("start", start), ("goal", goal)] {
            if ui
                .button(name)
                .on_hover_text(format!("The task's {name} configuration"))
                .clicked()
            {
                s.pose = q;
                changed = true;
            }
        }
    });
    changed
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assets::SCENARIOS;
    use motioncone_core::gravity::{PlaneCase, SupportKind};

    #[test]
    fn every_gravity_plane_gives_a_valid_scenario_and_back() {
        let (name, text) = SCENARIOS[0];
        let mut s = Settings::from_toml(text, name).expect("loads");
        for (plane, _) in PLANES {
            set_plane(&mut s, plane);
            let scenario = s.scenario().unwrap_or_else(|e| panic!("{plane}: {e}"));
            let table = scenario.gravity.support() == SupportKind::Table;
            assert_eq!(table, matches!(plane, "horizontal" | "inclined"), "{plane}");
            if plane == "tilted" {
                assert!(matches!(scenario.gravity.plane, PlaneCase::Tilted(_)));
            }
        }
        set_plane(&mut s, "vertical");
        let back = s.scenario().expect("valid");
        assert!((back.grasp.force - s.grip).abs() < 1e-9 && back.grasp.fingers == 2);
    }
}
