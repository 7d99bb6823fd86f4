//! The frame's layout (the module docs of [`crate::app`] say which): the
//! panels' widths, the narrow layout's drawer, and the grasp panel's title
//! and picture, with what the pointer did to its handles.

use super::ViewerApp;
use crate::model::{Model, Settings};
use crate::ui::grasp_view::{self, Motion};
use eframe::egui;
use egui::{Color32, Rect};

/// Where the panels were laid out in the last frame (screen points).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PanelRects {
    /// The top bar.
    pub top: Rect,
    /// The controls on the left; in the narrow layout the drawer (sheet or
    /// left panel), `Rect::NOTHING` while it is closed.
    pub left: Rect,
    /// The grasp on the right; in the narrow layout the grasp's picture in
    /// the drawer (`Rect::NOTHING` while it is closed).
    pub right: Rect,
    /// The tab's content in the middle.
    pub central: Rect,
}

impl Default for PanelRects {
    fn default() -> Self {
        Self {
            top: Rect::NOTHING,
            left: Rect::NOTHING,
            right: Rect::NOTHING,
            central: Rect::NOTHING,
        }
    }
}

pub use crate::ui::narrow::{NARROW_BELOW, is_narrow};

/// The drawer's size in the narrow layout, for a window of `size` points:
/// a sheet along the bottom (its height) on a portrait window, a panel on
/// the left (its width) on a landscape one.
pub fn drawer_size(size: egui::Vec2) -> (bool, f32) {
    if size.y > size.x {
        (true, (size.y * 0.46).round())
    } else {
        (false, left_width(size.x))
    }
}

/// The widest a tooltip's text runs (egui's default: 500 points).
pub const TOOLTIP_WIDTH: f32 = 500.0;

/// The width tooltips wrap at in a window `width` points wide: egui's 500
/// points, or less on a phone, so a tooltip (its text, its frame and a
/// margin) is never wider than the window and cut at its edge.
pub fn tooltip_width(width: f32) -> f32 {
    TOOLTIP_WIDTH.min(width - 40.0).max(120.0)
}

/// Fit egui's style to the window each frame ([`tooltip_width`]); a no-op
/// while the width is unchanged.
pub fn fit_style(ctx: &egui::Context) {
    let want = tooltip_width(ctx.content_rect().width());
    if (ctx.global_style().spacing.tooltip_width - want).abs() > 0.5 {
        ctx.all_styles_mut(|s| s.spacing.tooltip_width = want);
    }
}

/// Width of the controls panel for a window `width` points wide.
pub fn left_width(width: f32) -> f32 {
    (width * 0.22).clamp(210.0, 300.0)
}

/// Width of the grasp panel for a window `width` points wide.
pub fn right_width(width: f32) -> f32 {
    (width * 0.26).clamp(200.0, 380.0)
}

/// What the pointer did to a handle of the grasp view.
type GraspDrag = Option<crate::edit::Gesture>;

/// The grasp panel's content: its title and the picture, as large as
/// `size` says once the title is placed; returns the picture's rect and
/// what the pointer did to a handle on it (the probe's grasp only, of the
/// `settings` the model is computed from: the Plan tab's is the playback's).
pub(super) fn grasp(
    ui: &mut egui::Ui,
    (model, settings): (&Model, &Settings),
    push: Motion,
    size: impl FnOnce(&egui::Ui) -> egui::Vec2,
    trace: &grasp_view::Trace,
) -> (Rect, GraspDrag) {
    let title = match model.support {
        motioncone_core::gravity::SupportKind::Fingers => "The grasp (gripper frame)",
        motioncone_core::gravity::SupportKind::Table => "The object on the table (table frame)",
    };
    ui.label(egui::RichText::new(title).strong());
    let size = size(ui);
    let at = ui.cursor().min;
    let editable = matches!(push, Motion::Probe).then_some(settings);
    let drag = grasp_view::show(ui, model, &model.pose, push, size, trace, editable);
    (Rect::from_min_size(at, size), drag)
}

impl ViewerApp {
    /// The narrow layout's drawer, when open: the grasp above the controls,
    /// as a sheet along the bottom (portrait) or a panel on the left
    /// (landscape). Returns the drawer's and the grasp picture's rects
    /// (`Rect::NOTHING` when closed).
    pub(super) fn drawer(
        &mut self,
        ui: &mut egui::Ui,
        screen: egui::Vec2,
        push: Motion,
        trace: &grasp_view::Trace,
    ) -> (Rect, Rect) {
        if !self.controls_open {
            return (Rect::NOTHING, Rect::NOTHING);
        }
        let (sheet, size) = drawer_size(screen);
        let panel = if sheet {
            egui::Panel::bottom("controls").exact_size(size)
        } else {
            egui::Panel::left("controls").exact_size(size)
        };
        let mut picture = Rect::NOTHING;
        let mut drag = None;
        let rect = panel
            .resizable(false)
            .show(ui, |ui| {
                let model = self.model.clone();
                let settings = self.doc.settings.clone();
                if ui.available_width() >= 560.0 {
                    // A wide sheet (a tablet): the grasp beside the controls.
                    let side = (ui.available_width() * 0.4).min(ui.available_height() - 30.0);
                    ui.horizontal_top(|ui| {
                        if let Some(m) = &model {
                            ui.vertical(|ui| {
                                ui.set_width(side);
                                (picture, drag) =
                                    grasp(ui, (m, &settings), push, |_| egui::vec2(side, side), trace);
                            });
                        }
                        ui.vertical(|ui| {
                            egui::ScrollArea::vertical().show(ui, |ui| self.side_panel(ui));
                        });
                    });
                } else {
                    // A phone: the grasp, small, scrolls away above the controls.
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        if let Some(m) = &model {
                            let side = ui.available_width().min(200.0);
                            (picture, drag) =
                                grasp(ui, (m, &settings), push, |_| egui::vec2(side, side), trace);
                        }
                        self.side_panel(ui);
                    });
                }
            })
            .response
            .rect;
        if let Some(m) = self.model.clone() {
            self.grasp_drag(&m, drag);
        }
        (rect, picture)
    }

    /// A handle used on the grasp view: the file edited by `crate::edit`
    /// and validated like any edit (refused, it is reverted with its reason).
    pub(super) fn grasp_drag(&mut self, model: &Model, drag: GraspDrag) {
        if let Some(g) = drag {
            crate::edit::apply(&mut self.doc.settings, &model.scenario, &model.pose, g);
            self.edited();
        }
    }

    /// The side panel (`ui::side_panel`), from what the app holds.
    pub(super) fn side_panel(&mut self, ui: &mut egui::Ui) {
        let side = crate::ui::side_panel::Side {
            model: self.model.as_ref(),
            refusal: self.refusal.as_ref(),
            load_error: self.load_error.as_deref(),
            link_notes: &self.link_notes,
            playing: self.plan.frame().is_some(),
        };
        crate::ui::side_panel::show(ui, &mut self.doc, &side, &mut self.commands);
    }

    /// Which windows are open, for the keyboard's Escape.
    pub(super) fn open_windows(&self) -> crate::ui::keys::Open {
        // The browser has no Open and Save windows.
        #[cfg_attr(target_arch = "wasm32", allow(unused_mut))]
        let mut open = crate::ui::keys::Open {
            keys: self.keys_help,
            glossary: self.glossary,
            validation: self.twist.validation.open,
            controls: self.controls_open,
            ..Default::default()
        };
        #[cfg(not(target_arch = "wasm32"))]
        {
            open.open_file = self.open_window.open;
            open.save = self.save_window.is_open();
        }
        open
    }

    /// No model (the settings never loaded): say why, where the tab would be.
    pub(super) fn no_model(&self, ui: &mut egui::Ui) {
        egui::CentralPanel::default().show(ui, |ui| {
            ui.colored_label(Color32::from_rgb(190, 20, 20), self.error().unwrap_or_default());
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_drawer_is_a_sheet_upright_and_a_side_panel_lying_down() {
        assert_eq!(drawer_size(egui::vec2(390.0, 844.0)), (true, 388.0));
        assert_eq!(drawer_size(egui::vec2(900.0, 600.0)), (false, left_width(900.0)));
    }
}
