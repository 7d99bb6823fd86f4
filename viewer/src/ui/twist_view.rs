//! The twist-space view: every pusher's motion cone in `[Vx, Vz, ωy]`, and a
//! probe twist judged by the exact stick test with the grip-force interval
//! that would make it stick. Its legend and the grasp's verdict are ordinary
//! egui text above the picture (so nothing is painted over the cones), and
//! the probe's tip carries one dot per pusher: filled where that pusher's
//! push sticks. One pusher is in focus at a time (its name in the legend,
//! or a click on its cone): drawn solid by [`crate::focus`], the others
//! faint. A click on a cone sets the probe inside it; the keyboard moves
//! the probe and turns the view ([`PROBE_KEYS`]).

use super::glossary::term_label;
use super::{slice_view, view3d};
use crate::focus;
use crate::model::{GraspState, Model, Settings};
use crate::region::StickRegion;
use crate::render::OrbitCamera;
use crate::scenes::{
    AXIS_LENGTH, PROBE_RADIUS, TwistLayers, UNCERTAIN, color_of, probe_tip, pusher_color, twist_dir,
    twist_mesh,
};
use crate::verdict::{
    interval_header, interval_tip, outcome_sentence, probe_cells, robust_cell, robust_header,
    robust_sentence, robust_tip, uncertain_sentence, verdict,
};
use egui::{Color32, Rect, RichText, Sense, Stroke, Vec2};
use glam::Vec3;
use motioncone_core::Twist;
use std::sync::Arc;

/// The cached cap of the pusher in focus: which pusher, the cone it was
/// sampled from, and the cap.
type CapKey = (
    usize,
    Option<motioncone_core::curved::CurvedCone>,
    Option<StickRegion>,
    Option<StickRegion>,
);

/// What the view keeps between frames.
#[derive(Debug, Clone, Default)]
pub struct TwistView {
    /// The orbit camera.
    pub camera: OrbitCamera,
    /// The validation window (the 2000-push experiment), opened from the
    /// layer row.
    pub validation: super::validation_view::ValidationView,
    /// The curvature window (each exact face against its flat face),
    /// opened from the layer row; while open, its pusher's edges are
    /// labelled in the picture.
    pub bend: super::bend_view::BendView,
    /// The probe before the last click on the sphere set it, and whether
    /// this frame's click was a double-click (which resets the camera and
    /// so gives the probe back what its first click took).
    probe_before_click: Option<[f64; 3]>,
    double_clicked: bool,
    /// This frame's probe came from a click (not a key), so a double-click
    /// may give it back.
    asked_by_click: bool,
    /// The tab is stacked (a phone): the legend's sentences go under the
    /// picture.
    compact: bool,
    /// The pusher in focus on the Twist tab (index into the model's
    /// pushers; clamped when pushers are removed).
    pub focus: usize,
    /// The robust directions of the pusher in focus, sampled once per
    /// robust cone (a few thousand of the core's tests): the pusher, the
    /// cone they were sampled for, and the sample.
    robust_cache: Option<(usize, motioncone_core::robust::RobustCone, StickRegion)>,
    /// The cap of the pusher in focus ([`focus::cap_region`]): the pusher,
    /// the exact cone (or sampled set) it was sampled for, and the cap.
    cap_cache: Option<CapKey>,
    /// Give the probe's first field the keyboard focus next frame (the
    /// tour's step that asks for typing, started from the keyboard).
    focus_probe: bool,
}

/// The keys of the 3D view while it has the keyboard focus (Tab to it, or
/// click it), for the Keys window and the glossary.
pub const PROBE_KEYS: [(&str, &str); 5] = [
    (
        "arrows",
        "move the probe's tip that way on the sphere (3°; the Twist tab)",
    ),
    (
        "[  ]",
        "walk the probe along the rim of the cone in focus, just inside it",
    ),
    ("Shift+arrows", "turn the 3D view"),
    ("+  -", "zoom the 3D view in / out"),
    ("Home", "reset the 3D view"),
];

/// What the black rod of the picture is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rod {
    /// The probe twist of the Twist space tab.
    Probe,
    /// The planned push at the playback position.
    PlannedPush,
    /// No rod (the Plan tab before a plan, or between pushes).
    None,
}

/// A twist drawn as an extra rod from the origin to the unit sphere, with
/// a label at its tip: the plan's wanted and straight-to-goal twists.
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    /// The twist (SI, at the COM in object axes); only its direction shows.
    pub twist: Twist,
    /// Linear RGBA of the rod.
    pub color: [f32; 4],
    /// The label at its tip.
    pub label: String,
}

/// Red for warnings.
pub const WARN: Color32 = Color32::from_rgb(190, 20, 20);

/// An RGB triple as an egui colour.
pub fn color32(c: [f32; 3]) -> Color32 {
    let [r, g, b] = c.map(|x| (x.clamp(0.0, 1.0) * 255.0).round() as u8);
    Color32::from_rgb(r, g, b)
}

/// Axis labels of a twist view.
pub fn axis_labels() -> Vec<(Vec3, String)> {
    let l = AXIS_LENGTH + 0.12;
    vec![
        (Vec3::X * l, "Vx [mm/s]".into()),
        (Vec3::Y * l, "Vz [mm/s]".into()),
        (Vec3::Z * l, "ωy·L [mm/s]".into()),
    ]
}

/// A small square of colour in a line of text.
fn swatch(ui: &mut egui::Ui, color: Color32) {
    let (r, _) = ui.allocate_exact_size(Vec2::splat(12.0), Sense::hover());
    ui.painter().rect_filled(r.shrink(1.0), 1.0, color);
}

/// A dot: filled (sticks) or a ring (slips).
fn dot(painter: &egui::Painter, centre: egui::Pos2, color: Color32, filled: bool) {
    if filled {
        painter.circle_filled(centre, 4.5, color);
        painter.circle_stroke(centre, 4.5, Stroke::new(1.0, Color32::from_gray(20)));
    } else {
        painter.circle_filled(centre, 4.5, Color32::WHITE);
        painter.circle_stroke(centre, 4.5, Stroke::new(2.0, color));
    }
}

/// The legend above the picture: the pushers' colours and the rod, then
/// (unless `compact`: a phone's stacked tab puts them under the picture)
/// [`legend_notes`].
fn legend(ui: &mut egui::Ui, model: &Model, rod: Rod, compact: bool, focus: Option<&mut usize>) {
    ui.horizontal_wrapped(|ui| {
        let mut focus = focus;
        for (i, p) in model.pushers.iter().enumerate() {
            swatch(ui, color32(pusher_color(&p.name)));
            let name = RichText::new(&p.name).color(color32(pusher_color(&p.name)));
            match focus.as_deref_mut() {
                Some(f) => {
                    if ui
                        .selectable_label(*f == i, name.strong())
                        .on_hover_text("Bring this pusher's cone into focus: solid, with its edges")
                        .clicked()
                    {
                        *f = i;
                    }
                }
                None => {
                    ui.label(name);
                }
            }
        }
        let what = match rod {
            Rod::Probe => {
                "black rod: the probe twist; at its tip a dot per pusher, filled if that push sticks"
            }
            Rod::PlannedPush => "black rod: the planned push now playing",
            Rod::None => "",
        };
        if !what.is_empty() {
            ui.separator();
            ui.label(what);
        }
    });
    if !compact {
        legend_notes(ui, model, rod);
    }
}

/// The legend's sentences: how ω is drawn, the robust cones, the purple.
fn legend_notes(ui: &mut egui::Ui, model: &Model, rod: Rod) {
    ui.label(format!(
        "Each cone is a set of directions, drawn to the unit sphere. ω is drawn as ωy·L with L = {:.1} mm, \
         the object's radius of gyration, so turning and sliding compare.",
        model.length * 1e3
    ))
    .on_hover_text(
        "L converts a rotation rate into a speed: an object turning at ω moves its typical point at ω·L.",
    );
    if let Some(s) = robust_sentence(model) {
        ui.label(s);
    }
    if rod == Rod::Probe
        && let Some(s) = uncertain_sentence(model)
    {
        ui.label(RichText::new(s).color(color32(UNCERTAIN)));
    }
}

/// The verdict above the picture when the support does not simply hold.
pub fn banner(ui: &mut egui::Ui, model: &Model) {
    let v = verdict(model);
    if !v.ok {
        ui.label(RichText::new(&v.headline).color(WARN).strong());
        ui.label(RichText::new(&v.detail).color(WARN));
    }
}

impl TwistView {
    /// The 3D picture with its legend, `height` points tall in all (also
    /// used by the plan view, with its `markers`, where `layers.highlight`
    /// is the pusher of the push playing). With the probe's rod the legend's
    /// names and a click on a cone choose the pusher in focus, and the
    /// result is the probe (display units) a click or a key asked for.
    pub fn picture(
        &mut self,
        ui: &mut egui::Ui,
        model: &Model,
        layers: TwistLayers,
        rod: Rod,
        markers: &[Marker],
        height: f32,
    ) -> Option<[f64; 3]> {
        let top = ui.cursor().top();
        let probe = rod == Rod::Probe;
        let n = model.pushers.len();
        self.focus = self.focus.min(n.saturating_sub(1));
        legend(ui, model, rod, self.compact, probe.then_some(&mut self.focus));
        banner(ui, model);
        let used = ui.cursor().top() - top;
        let mut layers = layers;
        if probe {
            layers.highlight = (n > 0).then_some(self.focus);
        }
        let mut mesh = twist_mesh(model, &layers);
        if let Some(f) = layers.highlight
            && let Some(p) = model.pushers.get(f)
        {
            self.refresh_cap(model, f);
            let robust = if layers.robust {
                self.robust_region(model, f).cloned()
            } else {
                None
            };
            let cap = self.cap_cache.as_ref().and_then(|c| c.3.as_ref());
            focus::draw(&mut mesh, p, model.length, &layers, cap, robust.as_ref());
        }
        let mut labels = axis_labels();
        // The curvature window's pusher: its edges as rods, named e1…e4.
        if self.bend.open
            && let Some(cone) = model
                .pushers
                .get(self.bend.pusher)
                .and_then(|p| p.polyhedral.as_ref())
        {
            let c = color_of(&model.scenario, self.bend.pusher).map(|x| x * 0.6);
            for (i, e) in cone.edges().iter().enumerate() {
                if let Some(d) = twist_dir(*e, model.length) {
                    mesh.rod(Vec3::ZERO, d, PROBE_RADIUS * 0.6, [c[0], c[1], c[2], 1.0]);
                    labels.push((d * 1.06, super::bend_view::edge_name(i)));
                }
            }
        }
        for m in markers {
            if let Some(d) = twist_dir(m.twist, model.length) {
                let from = mesh.opaque.len();
                mesh.rod(Vec3::ZERO, d, PROBE_RADIUS * 0.8, m.color);
                mesh.show_through(from);
                labels.push((d * 1.06, m.label.clone()));
            }
        }
        let size = egui::vec2(ui.available_width(), (height - used).max(120.0));
        let (response, mut placer) = view3d::show(
            ui,
            "twist",
            &mut self.camera,
            Arc::new(mesh),
            size,
            &labels,
            probe,
        );
        self.double_clicked = response.double_clicked();
        let mut asked = None;
        self.asked_by_click = false;
        if probe
            && response.clicked()
            && let Some(at) = response.interact_pointer_pos()
        {
            asked = self.click(model, response.rect, at, layers.curved);
            self.asked_by_click = asked.is_some();
        }
        if probe
            && response.has_focus()
            && let Some(p) = self.keys(ui, model)
        {
            asked = Some(p);
            self.asked_by_click = false;
        }
        crate::spots::mark(ui, crate::spots::Spot::TwistView, response.rect);
        if probe
            && model.state != GraspState::Lost
            && let Some(tip) = probe_tip(model)
            && let Some(at) = view3d::project(&self.camera, response.rect, tip)
        {
            // One dot per pusher beside the tip, placed clear of the labels.
            let painter = ui.painter_at(response.rect);
            let n = model.pushers.len() as f32;
            let size = Vec2::new(14.0 * n + 4.0, 14.0);
            let group = placer.spot(at, 6.0, size, "probe verdicts");
            painter.rect_filled(group, 3.0, Color32::from_white_alpha(200));
            for (i, p) in model.pushers.iter().enumerate() {
                let centre = group.left_center() + Vec2::new(9.0 + 14.0 * i as f32, 0.0);
                let filled = p.probe.is_some_and(|r| r.sticks);
                dot(&painter, centre, color32(pusher_color(&p.name)), filled);
            }
            painter.circle_filled(at, 3.0, Color32::BLACK);
            placer.mark("probe tip", Rect::from_center_size(at, Vec2::splat(6.0)));
        }
        placer.finish(ui.ctx());
        asked
    }

    /// The robust directions of pusher `i` (sampled with the core's robust
    /// test), from the cache while its robust cone is unchanged.
    fn robust_region(&mut self, model: &Model, i: usize) -> Option<&StickRegion> {
        let cone = model.pushers.get(i)?.robust.as_ref()?;
        let fresh = self
            .robust_cache
            .as_ref()
            .is_some_and(|(j, c, _)| *j == i && c == cone);
        if !fresh {
            let region = focus::robust_region(&model.pushers[i], model.length)?;
            self.robust_cache = Some((i, cone.clone(), region));
        }
        self.robust_cache.as_ref().map(|(_, _, r)| r)
    }

    /// Sample the cap of pusher `i` unless the cache holds it for its cone.
    fn refresh_cap(&mut self, model: &Model, i: usize) {
        let Some(p) = model.pushers.get(i) else { return };
        let fresh = self
            .cap_cache
            .as_ref()
            .is_some_and(|(j, c, r, _)| *j == i && *c == p.curved && *r == p.region);
        if !fresh {
            self.cap_cache = Some((i, p.curved.clone(), p.region.clone(), focus::cap_region(model, i)));
        }
    }

    /// The cap of pusher `i`, sampled now if the cache holds another.
    fn cap(&mut self, model: &Model, i: usize) -> Option<&StickRegion> {
        self.refresh_cap(model, i);
        self.cap_cache.as_ref().and_then(|c| c.3.as_ref())
    }

    /// A click at `at` in the picture `rect`: on a cone's surface, that
    /// pusher comes into focus and the probe is set to the direction there,
    /// moved inside the cone until the core says its push sticks; elsewhere
    /// on the unit sphere (or anywhere while the exact cones are not
    /// drawn), the probe is set to that direction.
    fn click(&mut self, model: &Model, rect: Rect, at: egui::Pos2, cones: bool) -> Option<[f64; 3]> {
        let ray = view3d::ray(&self.camera, rect, at);
        let focused = self.focus;
        if !cones {
            return view3d::pick_on_sphere(&self.camera, rect, at).map(|p| focus::probe_at(p, model));
        }
        let cap = self.cap(model, focused).cloned();
        if let Some((i, d)) = focus::pick(model, ray, Some(focused), cap.as_ref()) {
            self.focus = i;
            let cap = self.cap(model, i)?.clone();
            return focus::inside(model, i, d, &cap);
        }
        view3d::pick_on_sphere(&self.camera, rect, at).map(|p| focus::probe_at(p, model))
    }

    /// The probe keys while the picture has the keyboard focus
    /// ([`PROBE_KEYS`]): arrows move the tip on the sphere as seen, `[`
    /// and `]` walk along the rim of the cone in focus.
    fn keys(&mut self, ui: &egui::Ui, model: &Model) -> Option<[f64; 3]> {
        use egui::{Key, Modifiers};
        let count = |k: Key| ui.input_mut(|i| i.count_and_consume_key(Modifiers::NONE, k)) as f32;
        let right = count(Key::ArrowRight) - count(Key::ArrowLeft);
        let up = count(Key::ArrowUp) - count(Key::ArrowDown);
        let walk = count(Key::CloseBracket) - count(Key::OpenBracket);
        let centre = focus::surface(model.pushers.get(self.focus)?, model.length, None).map(|s| s.centre);
        let d = probe_tip(model).or(centre)?;
        if walk != 0.0 {
            let cap = self.cap(model, self.focus)?.clone();
            return focus::along_rim(model, self.focus, d, 4 * walk as i32, &cap);
        }
        if right == 0.0 && up == 0.0 {
            return None;
        }
        let eye = self.camera.eye();
        let forward = (self.camera.target - eye).normalize_or_zero();
        let r = forward.cross(Vec3::Y).normalize_or_zero();
        let u = r.cross(forward);
        // Perpendicular to the tip, so the step is a turn on the sphere.
        let along = (r * right + u * up) - d * d.dot(r * right + u * up);
        let step = PROBE_STEP.to_radians();
        let moved = d * step.cos() + along.normalize_or_zero() * step.sin();
        Some(focus::probe_at(moved.normalize_or_zero(), model))
    }

    /// Give the probe's first field the keyboard focus on the next frame
    /// (a tour step that asks for typing, started from the keyboard).
    pub fn focus_probe_field(&mut self) {
        self.focus_probe = true;
    }

    /// The layers' checkboxes and the windows' toggles, one wrapped row.
    fn layer_toggles(&mut self, ui: &mut egui::Ui, model: &Model, layers: &mut TwistLayers) {
        ui.horizontal_wrapped(|ui| {
            ui.checkbox(&mut layers.curved, "exact cones (surfaces)")
                .on_hover_text("The exact motion cone: every twist the pusher can cause while it sticks.");
            ui.checkbox(&mut layers.polyhedral, "polyhedral cones (edges)")
                .on_hover_text(
                    "The usual approximation: the cone spanned by the exact cone's edge directions only.",
                );
            ui.checkbox(&mut layers.gravity_free, "gravity-free cones (wire)").on_hover_text(
                "The cone the object would have without its weight; as the grip force grows the real cone \
                 tends to it.",
            );
            ui.toggle_value(&mut self.bend.open, "Curved faces")
                .on_hover_text(
                    "Each face of the exact cone against the flat face the polyhedral cone puts through the \
                     same two edges, unrolled so the bend shows, with its largest angle.",
                );
            ui.toggle_value(&mut self.validation.open, "Validation: 2000 pushes")
                .on_hover_text(
                    "2000 random pushes, each judged by the exact test and by the polyhedral cone: where \
                     they disagree.",
                );
            ui.checkbox(&mut layers.uncertain, crate::verdict::AMBIGUOUS_LAYER)
                .on_hover_text(crate::verdict::ambiguous_tip(model));
            if model.uncertainty.is_some() {
                ui.checkbox(&mut layers.robust, "robust cones (dark)")
                    .on_hover_text(
                        "The pushes that stick for every friction, grip and mass in the box set under \
                     Uncertainty: the intersection of two exact cones, at the box's weakest and strongest \
                     corners.",
                    );
            }
        });
    }

    /// The whole tab. Returns true when the probe changed.
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        model: &Model,
        settings: &mut Settings,
        layers: &mut TwistLayers,
    ) -> bool {
        self.compact = ui.available_width() < STACK_BELOW || ui.available_height() < STACK_SHORTER;
        if self.compact {
            return self.show_stacked(ui, model, settings, layers);
        }
        self.layer_toggles(ui, model, layers);
        // The table, and two lines for the sentence under it.
        let sentence = if outcome_sentence(model).is_some() {
            40.0
        } else {
            0.0
        };
        let probe_height = 64.0 + 24.0 * model.pushers.len() as f32 + sentence;
        let height = ui.available_height() - probe_height;
        // The slice beside the 3D view: about two fifths of the width, so
        // both stay readable from 1024 points wide up.
        let gap = ui.spacing().item_spacing.x;
        let slice_width = ((ui.available_width() - gap) * 0.4).max(180.0);
        let width = ui.available_width() - gap - slice_width;
        let mut changed = false;
        ui.horizontal_top(|ui| {
            let column = egui::Layout::top_down(egui::Align::Min);
            ui.allocate_ui_with_layout(egui::vec2(width, height), column, |ui| {
                ui.set_width(width);
                changed |= self.probe_picture(ui, model, settings, *layers, height);
            });
            ui.allocate_ui_with_layout(egui::vec2(slice_width, height), column, |ui| {
                ui.set_width(slice_width);
                changed |= slice_view::show(ui, model, settings, *layers, false);
            });
        });
        let probe = ui.scope(|ui| probe_panel(ui, model, settings, &mut self.focus_probe));
        crate::spots::mark(ui, crate::spots::Spot::Probe, probe.response.rect);
        probe.inner || changed
    }
}

impl TwistView {
    /// The picture with the probe's rod; a click on the sphere sets the
    /// probe, and a double-click (which resets the view) gives the probe
    /// back what its first click took. True when the probe changed.
    fn probe_picture(
        &mut self,
        ui: &mut egui::Ui,
        model: &Model,
        settings: &mut Settings,
        layers: TwistLayers,
        height: f32,
    ) -> bool {
        let asked = self.picture(ui, model, layers, Rod::Probe, &[], height);
        if self.double_clicked {
            if let Some(old) = self.probe_before_click.take() {
                settings.probe = old;
                return true;
            }
        } else if let Some(p) = asked {
            self.probe_before_click = self.asked_by_click.then_some(settings.probe);
            settings.probe = p;
            return true;
        }
        false
    }
}

/// How far one arrow key turns the probe's tip (deg).
const PROBE_STEP: f32 = 3.0;

/// Narrower than this (points, a phone), the tab stacks: the 3D view the
/// whole width, the slice and the probe table below it.
pub const STACK_BELOW: f32 = 560.0;

/// Shorter than this (points: a tablet with the Controls sheet open, a
/// phone on its side), the tab stacks too: side by side, the toggles and
/// notes above the 3D view left it a strip a few tens of points tall.
pub const STACK_SHORTER: f32 = 520.0;

impl TwistView {
    /// The tab on a phone: the cones first and the whole width, the
    /// layers' toggles, the slice and the probe table scrolled below them.
    fn show_stacked(
        &mut self,
        ui: &mut egui::Ui,
        model: &Model,
        settings: &mut Settings,
        layers_mut: &mut TwistLayers,
    ) -> bool {
        // The picture is drawn with the layers as they were: its toggles
        // come after it (a click repaints, and the next frame shows it).
        let layers = *layers_mut;
        let mut changed = false;
        // At least 240 points of cones, but room left for the scrolled part
        // (a phone with the sheet open has little height).
        let height = (ui.available_height() * 0.66)
            .max(240.0)
            .min(ui.available_height() - 80.0);
        changed |= self.probe_picture(ui, model, settings, layers, height);
        egui::ScrollArea::both().show(ui, |ui| {
            self.layer_toggles(ui, model, layers_mut);
            legend_notes(ui, model, Rod::Probe);
            // The toggles above may have just changed the layers.
            changed |= slice_view::show(ui, model, settings, *layers_mut, true);
            let probe = ui.scope(|ui| probe_panel(ui, model, settings, &mut self.focus_probe));
            crate::spots::mark(ui, crate::spots::Spot::Probe, probe.response.rect);
            changed |= probe.inner;
        });
        changed
    }
}

/// The probe's inputs and, per pusher, its verdict. `focus_first`: give Vx
/// the keyboard focus now (and clear the request).
fn probe_panel(ui: &mut egui::Ui, model: &Model, settings: &mut Settings, focus_first: &mut bool) -> bool {
    let mut changed = false;
    ui.horizontal_wrapped(|ui| {
        ui.label(RichText::new("Probe twist").strong()).on_hover_text(
            "A velocity of the object in the grasp (at its centre of mass, in object axes): slide Vx, Vz \
             and turn ωy. Drag the numbers or type them (Tab to the next, Enter to apply, the up and down arrows to step).",
        );
        changed |= super::probe_fields::fields(ui, &mut settings.probe, focus_first);
    });
    egui::Grid::new("probe").striped(true).show(ui, |ui| {
        ui.label(RichText::new("pusher").strong());
        term_label(
            ui,
            RichText::new("exact test").strong(),
            "Does the pusher stick to the object while it moves with this twist? Checked directly: is the \
             force the pusher must supply inside its friction cone?",
            "Stick / slip",
        );
        term_label(
            ui,
            RichText::new("polyhedral cone").strong(),
            "Is the twist inside the polyhedral approximation of the cone?",
            "Polyhedral vs exact",
        );
        term_label(
            ui,
            RichText::new(interval_header(model)).strong(),
            interval_tip(model),
            "Grip interval",
        );
        if let Some(h) = robust_header(model) {
            ui.label(RichText::new(h).strong())
                .on_hover_text(robust_tip(model));
        }
        ui.end_row();
        for p in &model.pushers {
            ui.colored_label(color32(pusher_color(&p.name)), &p.name);
            let [exact, poly, last] = probe_cells(model, p.probe);
            let color = match p.probe {
                _ if model.state == GraspState::Lost => Color32::from_gray(90),
                Some(r) if r.sticks => Color32::from_rgb(20, 130, 40),
                Some(_) => WARN,
                None => Color32::from_gray(90),
            };
            ui.colored_label(color, exact);
            ui.label(poly);
            ui.label(last);
            if let Some(cell) = robust_cell(model, p.probe) {
                let color = match p.probe.and_then(|r| r.robust) {
                    Some(true) => Color32::from_rgb(20, 130, 40),
                    Some(false) => WARN,
                    None => Color32::from_gray(90),
                };
                ui.colored_label(color, cell);
            }
            ui.end_row();
        }
    });
    // What each push does, as a sentence: it wraps at any width, where a
    // column would push the table off a phone.
    if let Some(s) = outcome_sentence(model) {
        term_label(
            ui,
            RichText::new(s).color(Color32::from_gray(70)),
            "What the object does: it sticks (certain) when nothing else balances the forces; when it \
             slips, it slides along the pusher, pivots about an end or rides along in the fingers.",
            "What happens",
        );
    }
    changed
}
