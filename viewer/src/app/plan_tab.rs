//! The Plan tab's central area: the planner's controls, the tree, and the
//! twist picture at the current node with what the step in progress wanted
//! and pushed.

use super::ViewerApp;
use crate::model::Model;
use crate::ui::twist_view::{Marker, Rod};
use eframe::egui;
use egui::Color32;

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
        use crate::ui::plan_explain::{
            DIRECTION_TIP, shows_wanted, step_text, straight_sentence, straight_to_goal,
        };
        let mut markers = Vec::new();
        let Some(f) = frame else {
            return markers;
        };
        let names: Vec<String> = model.pushers.iter().map(|p| p.name.clone()).collect();
        if self.plan.run.is_none()
            && let Some(o) = &self.plan.outcome
            && let Some((k, chosen)) = f.push
            && let Some(origin) = o.result.origins().get(f.step).copied()
        {
            let name = names.get(k).map_or("?", String::as_str);
            if shows_wanted(origin.reached) {
                markers.push(Marker {
                    twist: origin.wanted,
                    color: [0.45, 0.45, 0.50, 1.0],
                    label: "wanted".into(),
                });
            }
            let position = self.plan.position();
            let mut position = position.chars();
            let position: String = position
                .next()
                .map(|c| c.to_uppercase().chain(position).collect())
                .unwrap_or_default();
            ui.label(step_text(
                &position,
                origin.reached,
                name,
                origin.wanted,
                chosen,
                model.length,
            ))
            .on_hover_text(DIRECTION_TIP);
            // A robust plan's push, by the core's robust test at both of
            // the box's corners (the probe on this tab is the push).
            if let (Some(u), Some(robust)) = (
                o.config.robust,
                model.pushers.get(k).and_then(|p| p.probe).and_then(|p| p.robust),
            ) {
                ui.label(crate::ui::plan_explain::robust_push_words(
                    name,
                    &crate::verdict::box_text(&u),
                    robust,
                ));
            }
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
        crate::spots::mark(ui, crate::spots::Spot::PlanControls, controls.response.rect);
        let h = ui.available_height();
        let w = ui.available_width();
        if self.plan.run.is_some() {
            self.plan.tree(ui, egui::vec2(w, h * 0.34), Some(&model.scenario));
            if let Some(r) = &self.plan.run {
                r.estimate_plot(ui, egui::vec2(w, (h * 0.16).max(90.0)));
            }
        } else {
            self.plan.tree(ui, egui::vec2(w, h * 0.42), Some(&model.scenario));
        }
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
            None if self.plan.run.is_some() => {
                "Cones where the run's object is now; nothing is pushed.".into()
            }
            None => "Cones at the start.".into(),
        };
        ui.label(caption);
        let markers = self.plan_markers(ui, model, frame);
        let rest = ui.available_height();
        // Not the probe's rod: a click picks nothing (the rod is the push).
        let _ = self.twist.picture(ui, model, layers, rod, &markers, rest);
    }
}
