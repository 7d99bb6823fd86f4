//! The side panel's object controls: each pusher's name, kind (point or
//! line), friction and a Remove button, a button that adds a pusher, and a
//! new outline from a template. The picture's handles do the rest
//! (`crate::edit`); every edit here is validated by the core as the
//! sliders' are, and a refused one is undone with its reason under it.

use super::controls::{Refusal, note, refused, slider};
use crate::edit::pushers::{self, Kind};
use crate::edit::template::{SHAPES, Template};
use crate::model::Settings;
use egui::{DragValue, RichText, Slider, TextEdit};

/// The pushers' controls; the label of the control that changed, if one did.
pub fn pushers(ui: &mut egui::Ui, s: &mut Settings, refusal: Option<&Refusal>) -> Option<String> {
    let mut edited = None;
    ui.label(RichText::new("Pushers").strong()).on_hover_text(
        "Each pusher presses on one face of the object. Drag a pusher's ends along the outline in the \
         grasp picture.",
    );
    let mut remove = None;
    let mut switch = None;
    let only = s.file.pusher.len() == 1;
    for (i, p) in s.file.pusher.iter_mut().enumerate() {
        let name_control = format!("pusher {} name", i + 1);
        ui.horizontal_wrapped(|ui| {
            let r = ui
                .add(TextEdit::singleline(&mut p.name).desired_width(80.0))
                .on_hover_text("The pusher's name, unique in the file");
            // A reader and the tests find the field by this name.
            r.widget_info(|| egui::WidgetInfo::labeled(egui::Role::TextInput, true, &name_control));
            note(&mut edited, &name_control, r.changed());
            let kind = pushers::kind(p);
            for (k, word) in [(Kind::Point, "point"), (Kind::Line, "line")] {
                let tip = match k {
                    Kind::Point => "A point contact, at the middle of the line",
                    Kind::Line => "A line contact along the face, 10 mm about the point",
                };
                if ui.selectable_label(kind == k, word).on_hover_text(tip).clicked() && kind != k {
                    switch = Some((i, k));
                }
            }
            let tip = if only {
                "A scenario needs at least one pusher"
            } else {
                "Remove this pusher"
            };
            let r = ui
                .add_enabled(!only, egui::Button::new("remove"))
                .on_hover_text(tip);
            if r.clicked() {
                remove = Some(i);
            }
        });
        refused(ui, refusal, &name_control);
        let name = format!("{} friction μp", p.name);
        let changed = slider(ui, &name, Slider::new(&mut p.friction, 0.0..=1.5))
            .on_hover_text(
                "Coulomb friction between this pusher and the object: a wider friction cone lets the pusher \
                 drag the object sideways while it sticks.",
            )
            .changed();
        note(&mut edited, &name, changed);
        refused(ui, refusal, &name);
    }
    if let Some((i, k)) = switch {
        pushers::set_kind(&mut s.file, i, k);
        edited = Some("pushers".into());
    }
    if let Some(i) = remove {
        pushers::remove(&mut s.file, i);
        edited = Some("pushers".into());
    }
    let add = ui.button("Add a pusher").on_hover_text(
        "A point pusher in the middle of the outline's longest free stretch; drag it from there.",
    );
    if add.clicked() {
        pushers::add(&mut s.file);
        edited = Some("pushers".into());
    }
    refused(ui, refusal, "pushers");
    edited
}

/// The outline's controls: how to edit it on the picture, and a template
/// with its sizes; the label of the control that changed, if one did.
pub fn outline(ui: &mut egui::Ui, s: &mut Settings, refusal: Option<&Refusal>) -> Option<String> {
    // Folded by default: the panel's foot (Copy link) stays in view, and
    // the picture's handles show how to edit without it.
    egui::CollapsingHeader::new(RichText::new("Outline and templates").strong())
        .default_open(false)
        .show(ui, |ui| outline_body(ui, s, refusal))
        .body_returned
        .flatten()
}

fn outline_body(ui: &mut egui::Ui, s: &mut Settings, refusal: Option<&Refusal>) -> Option<String> {
    let plane = s.file.gravity.as_ref().and_then(|g| g.plane.as_deref());
    let on_table = matches!(plane, Some("horizontal" | "inclined"));
    let patch = if on_table {
        ""
    } else {
        " Drag the finger patch's ring to hold the object elsewhere."
    };
    let n = s.file.object.polygon.len();
    let vertices = if n > crate::edit::outline::MAX_EDITABLE_VERTICES {
        format!(
            "This outline has {n} vertices, more than the {} that can be edited on the picture: edit them \
             in its file (or start from a template below).",
            crate::edit::outline::MAX_EDITABLE_VERTICES
        )
    } else {
        "On the grasp picture: drag a vertex (a small square), click a + to add one, double-click a vertex \
         to delete it."
            .to_string()
    };
    ui.label(
        RichText::new(format!(
            "{vertices} Drag a pose's cross (start: dark, goal: blue-grey) to move it, its knob to turn it.{patch}"
        ))
        .small(),
    );
    let id = egui::Id::unique("object template");
    let mut t: Template = ui.data(|d| d.get_temp(id)).unwrap_or_default();
    ui.horizontal_wrapped(|ui| {
        egui::ComboBox::from_label("template")
            .selected_text(t.shape.name())
            .show_ui(ui, |ui| {
                for shape in SHAPES {
                    ui.selectable_value(&mut t.shape, shape, shape.name());
                }
            });
    });
    let (height, thickness) = t.shape.sizes();
    ui.horizontal_wrapped(|ui| {
        let size = |ui: &mut egui::Ui, v: &mut f64, what: &str| {
            ui.add(DragValue::new(v).range(2.0..=500.0).speed(0.5).suffix(" mm"))
                .on_hover_text(what);
        };
        size(
            ui,
            &mut t.width,
            "Overall width (the hexagon's across its corners)",
        );
        if height {
            size(ui, &mut t.height, "Overall height");
        }
        if thickness {
            size(ui, &mut t.thickness, "Thickness of the bars");
        }
    });
    let mut edited = None;
    let r = ui.button("New object from the template").on_hover_text(
        "Replace the outline with the template's, with three line pushers on its outer faces, the finger \
         patch where it has the most room and the start at q = 0 (Undo brings the old object back).",
    );
    if r.clicked() {
        t.apply(s);
        // A document of its own, never saved: it proposes a name of its own
        // (`crate::origin`), not the file it replaced.
        let made: u32 = ui.data(|d| d.get_temp(id.with("made"))).unwrap_or(0) + 1;
        ui.data_mut(|d| d.insert_temp(id.with("made"), made));
        let name = crate::origin::slug(t.shape.name());
        let name = if name.len() == 1 {
            format!("{name}-shape")
        } else {
            name
        };
        s.source = if made == 1 {
            format!("{name}.toml")
        } else {
            format!("{name}-{made}.toml")
        };
        edited = Some("template".into());
    }
    refused(ui, refusal, "template");
    ui.data_mut(|d| d.insert_temp(id, t));
    edited
}
