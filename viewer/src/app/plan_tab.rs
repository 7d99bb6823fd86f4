//! The Plan tab's central area: the planner's controls, the tree, and the
//! twist picture at the current node with what the step in progress wanted
//! and pushed.

use super::ViewerApp;
use crate::model::Model;
use crate::ui::twist_view::{Marker, Rod};
use eframe::egui;
use egui::Color32;
use motioncone_core::Twist;
use motioncone_core::planner::Reached;
use motioncone_core::units::twist_to_display;

impl ViewerApp {
    /// Under the plan's tree: what the step in progress wanted and pushed,
    /// and the straight-to-goal twist's verdict per pusher; returned as the
    /// rods the twist picture draws beside the push (black).
    fn plan_markers(
        &self,
        ui: &mut egui::Ui,
        model: &Model,
        frame: Option<crate::playback::Frame>,
    ) -> Vec<Marker> {
        use crate::ui::plan_explain::{how_word, straight_sentence, straight_to_goal};
        let mut markers = Vec::new();
        let (Some(o), Some(f)) = (&self.plan.outcome, frame) else {
            return markers;
        };
        let names: Vec<String> = model.pushers.iter().map(|p| p.name.clone()).collect();
        if let Some((k, chosen)) = f.push
            && let Some(origin) = o.result.origins().get(f.step).copied()
        {
            let name = names.get(k).map_or("?", String::as_str);
            let show = |v: Twist| {
                let [x, z, w] = twist_to_display(v);
                let f = |v: f64| motioncone_core::units::fixed(v, 1);
                format!("[{} mm/s, {} mm/s, {} deg/s]", f(x), f(z), f(w))
            };
            let text = if origin.reached == Reached::Straight {
                format!(
                    "Step {}: a straight push by {name}, {}, to the plan's next pose; it sticks.",
                    f.step,
                    show(chosen)
                )
            } else if origin.wanted == chosen {
                format!(
                    "Step {}: pushed {} by {name} ({}): the twist toward the target stuck as it was.",
                    f.step,
                    show(chosen),
                    how_word(origin.reached)
                )
            } else {
                markers.push(Marker {
                    twist: origin.wanted,
                    color: [0.45, 0.45, 0.50, 1.0],
                    label: "wanted".into(),
                });
                format!(
                    "Step {}: wanted {} (grey rod), which slipped; pushed {} by {name} instead (black rod, {}).",
                    f.step,
                    show(origin.wanted),
                    show(chosen),
                    how_word(origin.reached)
                )
            };
            ui.label(text);
        }
        if let Some((v, verdicts)) = straight_to_goal(&model.scenario, &model.grasp, &f.pose) {
            markers.push(Marker {
                twist: v,
                color: [0.80, 0.10, 0.10, 1.0],
                label: "to goal".into(),
            });
            ui.colored_label(
                Color32::from_rgb(170, 20, 20),
                format!("Red rod: {}", straight_sentence(&names, &verdicts)),
            );
        }
        markers
    }

    /// The Plan tab: controls, tree, and the cones at the current node.
    pub(super) fn plan_tab(
        &mut self,
        ui: &mut egui::Ui,
        model: &Model,
        frame: Option<crate::playback::Frame>,
    ) {
        let scenario = self.doc.settings.scenario().ok();
        let controls = ui.scope(|ui| self.plan.controls(ui, scenario.as_ref(), self.doc.settings.grip));
        crate::tour::mark(ui, crate::tour::Spot::PlanControls, controls.response.rect);
        let h = ui.available_height();
        let w = ui.available_width();
        self.plan.tree(ui, egui::vec2(w, h * 0.42));
        let mut layers = self.doc.layers;
        layers.highlight = frame.and_then(|f| f.push.map(|p| p.0));
        // The rod is the push in progress; with none, there is no rod.
        layers.rod = layers.highlight.is_some();
        let rod = if layers.rod { Rod::PlannedPush } else { Rod::None };
        let caption = match frame.and_then(|f| f.push) {
            Some((k, _)) => format!(
                "Cones at the current node; the push in progress is {}'s.",
                model.pushers.get(k).map_or("?", |p| p.name.as_str())
            ),
            None => "Cones at the start.".into(),
        };
        ui.label(caption);
        let markers = self.plan_markers(ui, model, frame);
        let rest = ui.available_height();
        // Not the probe's rod: a click picks nothing (the rod is the push).
        let _ = self.twist.picture(ui, model, layers, rod, &markers, rest);
    }
}
