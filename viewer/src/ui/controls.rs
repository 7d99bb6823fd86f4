//! The side panel: scenario picker and every physical parameter, each with
//! its unit and a tooltip saying what it changes physically. Edits go into
//! [`Settings`]; the app re-validates them through the core.

use crate::model::Settings;
use egui::{DragValue, RichText, Slider};
use motioncone_core::scenario::file::GravityFile;

/// The Fig. 3 settings, as the scenario file names them.
const PLANES: [(&str, &str); 4] = [
    (
        "vertical",
        "(a) vertical plane: the fingers carry the whole weight",
    ),
    (
        "tilted",
        "(b) plane tilted from vertical: the fingers carry m g cos(tilt)",
    ),
    (
        "horizontal",
        "(c) horizontal table: no in-plane weight; the table supports the object",
    ),
    (
        "inclined",
        "(d) inclined table: the weight pulls down the slope, the table presses",
    ),
];

fn gravity(settings: &mut Settings) -> &mut GravityFile {
    settings.file.gravity.get_or_insert(GravityFile {
        g: None,
        direction: None,
        plane: None,
        angle: None,
    })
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
    let g = &mut s.file.grasp;
    (g.force, g.fingers) = if table {
        (None, Some(1))
    } else {
        (Some(grip), Some(2))
    };
}

/// Draw the physical controls; true when anything changed.
pub fn physics(ui: &mut egui::Ui, s: &mut Settings) -> bool {
    let mut changed = false;
    let plane = s
        .file
        .gravity
        .as_ref()
        .and_then(|g| g.plane.clone())
        .unwrap_or_else(|| "vertical".into());
    let on_table = matches!(plane.as_str(), "horizontal" | "inclined");

    ui.label(RichText::new("Grasp").strong());
    ui.add_enabled_ui(!on_table, |ui| {
        changed |= ui
            .add(
                Slider::new(&mut s.grip, 0.5..=60.0)
                    .logarithmic(true)
                    .text("grip force")
                    .suffix(" N"),
            )
            .on_hover_text(
                "Normal force of each finger. More grip grows the limit surface, so the fingers resist more \
                 sliding and the weight matters less: cones widen toward the gravity-free cone.",
            )
            .on_disabled_hover_text("On a table the object's weight presses it onto the support.")
            .changed();
    });
    let g = &mut s.file.grasp;
    changed |= ui
        .add(Slider::new(&mut g.friction, 0.05..=1.5).text("finger friction μc"))
        .on_hover_text(
            "Coulomb friction between fingers and object: scales the limit surface like the grip force.",
        )
        .changed();
    changed |= ui
        .add(
            Slider::new(&mut g.patch_radius, 0.5..=15.0)
                .text("patch radius")
                .suffix(" mm"),
        )
        .on_hover_text(
            "Radius of each finger's contact patch: a larger patch resists turning more (the limit \
             surface's moment axis grows), so pushes slide the object rather than turn it.",
        )
        .changed();
    changed |= ui
        .add(
            Slider::new(&mut s.file.object.mass, 1.0..=1000.0)
                .logarithmic(true)
                .text("mass")
                .suffix(" g"),
        )
        .on_hover_text("The object's mass: its weight shifts the pusher's cone and can make the grasp slip.")
        .changed();

    ui.label(RichText::new("Pushers").strong());
    for p in &mut s.file.pusher {
        changed |= ui
            .add(Slider::new(&mut p.friction, 0.0..=1.5).text(format!("{} friction μp", p.name)))
            .on_hover_text(
                "Coulomb friction between this pusher and the object: a wider friction cone lets the pusher \
                 drag the object sideways while it sticks.",
            )
            .changed();
    }

    ui.label(RichText::new("Gravity").strong());
    let mut new_plane = plane.clone();
    egui::ComboBox::from_label("plane")
        .selected_text(new_plane.clone())
        .show_ui(ui, |ui| {
            for (name, tip) in PLANES {
                ui.selectable_value(&mut new_plane, name.to_string(), name)
                    .on_hover_text(tip);
            }
        })
        .response
        .on_hover_text("The paper's Fig. 3 cases: where the object's weight goes.");
    if new_plane != plane {
        set_plane(s, &new_plane);
        changed = true;
    }
    if let Some(angle) = gravity(s).angle.as_mut() {
        changed |= ui
            .add(Slider::new(angle, 0.0..=90.0).text("plane angle").suffix("°"))
            .on_hover_text("Tilt from vertical (tilted) or incline from horizontal (inclined).")
            .changed();
    }
    changed
}

/// The configuration in the grasp; true when it changed.
pub fn pose(ui: &mut egui::Ui, s: &mut Settings, start: [f64; 3], goal: [f64; 3]) -> bool {
    let mut changed = false;
    ui.label(RichText::new("Configuration q").strong()).on_hover_text(
        "Where the object sits in the grasp, relative to the start: X, Z of the grasp point and θ.",
    );
    ui.horizontal(|ui| {
        for (v, unit) in s.pose.iter_mut().zip([" mm X", " mm Z", "° θ"]) {
            changed |= ui.add(DragValue::new(v).speed(0.2).suffix(unit)).changed();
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
    fn every_fig_3_plane_gives_a_valid_scenario_and_back() {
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
