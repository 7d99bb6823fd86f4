//! The glossary: the words the viewer uses, each in one or two plain
//! sentences, in a window the top bar's *Glossary* button opens. Written for
//! someone who has never read about motion cones, so it says the thing
//! itself and cites nothing.

use egui::RichText;

/// Every term with its explanation, in the order a newcomer meets them.
pub const TERMS: &[(&str, &str)] = &[
    (
        "Twist",
        "A velocity of the object in the grasp: how fast it slides (Vx, Vz) and turns (ωy), at its \
         centre of mass in its own axes. Only a twist's direction matters to whether a push sticks, \
         not its speed.",
    ),
    (
        "Wrench",
        "A force together with the torque it makes about a point: the force's two components and its \
         moment. Pushers, fingers and the weight all act on the object as wrenches.",
    ),
    (
        "Limit surface",
        "The boundary of the friction wrenches the fingers' contact can resist before the object slides \
         in the grasp; here it is an ellipsoid. While the object slides, the friction wrench lies on it \
         and the twist points along the surface's normal there.",
    ),
    (
        "Wrench set",
        "The wrenches a pusher can apply, limited by the friction at its contact, and carried together \
         with the weight to the fingers. Where it meets the limit surface lie the sliding pushes, and \
         their normals are the twists of the motion cone.",
    ),
    (
        "Motion cone",
        "The set of twists one pusher can give the object while the pusher does not slide on it. A push \
         inside the cone moves the object as commanded; one outside it slips at the pusher.",
    ),
    (
        "Stick / slip",
        "A push sticks when pusher and object move together without sliding at their contact: the force \
         the pusher must supply lies inside its friction cone. Otherwise it slips, and the object does \
         not move as planned.",
    ),
    (
        "Certain",
        "A push is certain when sticking is the only thing the object can do. Some pushes that can stick \
         are ambiguous: the object could also do something else, with forces that balance just as well: \
         ride along in the fingers (on a table: stay put) while the pusher falls away, or pivot about one \
         end of the pusher. The Twist space view paints those pushes purple, and purple means nothing \
         else there; a plan made with \"certain\" avoids them.",
    ),
    (
        "What happens",
        "What the object does under a push. Where it sticks, it stays on the pusher and slides in the \
         fingers (on a table: moves with the pusher over the table). Where it does not, it slides along \
         the pusher (left or right as the grasp picture is drawn, relative to the pusher), pivots about \
         one of its ends, or stays in the fingers (on a table: stays put) and leaves the pusher. The \
         grasp picture draws it as a dashed outline a moment later: grey where it sticks, in the \
         pusher's colour where it slips.",
    ),
    (
        "Polyhedral vs exact",
        "The exact cone is every twist whose push sticks; with gravity its faces curve. The polyhedral \
         cone has flat faces through the exact cone's edges only, so it is quicker to test but wrong near \
         the curved faces, on either side.",
    ),
    (
        "L",
        "The object's characteristic length (its radius of gyration). Turning at ω moves a typical point \
         at ω·L, so the views draw ω·L to compare turning with sliding.",
    ),
    (
        "Validation",
        "The 2000-random-push experiment the motion cone was first checked with, repeated on screen: each push is judged by the \
         exact test and by the chosen cone (the polyhedral one, or refined with K rays per face), and \
         the window counts where the two agree and where they do not.",
    ),
    (
        "K",
        "Rays per face of a refined cone: the flat-faced cone through K exact boundary rays on each \
         curved face instead of its two edges only. K = 1 is the polyhedral cone itself; as K grows \
         the refined cone becomes the exact one.",
    ),
    (
        "Robust",
        "Sticking for every friction, grip and mass in the box set under Uncertainty, not only for the \
         values in the file. Checked exactly at two corners of the box; a robust cone is the \
         intersection of the exact cones there.",
    ),
    (
        "As wanted",
        "A step of a plan whose twist, straight toward the pose the planner aimed for, stuck as it \
         was: it lay inside that pusher's motion cone.",
    ),
    (
        "Projected",
        "A step of a plan whose wanted twist slipped for every pusher, so the planner pushed the \
         closest twist on one pusher's exact cone instead; the plan then turns away from the straight \
         line.",
    ),
    (
        "Sampled",
        "A step of the baseline planner: its wanted twist slipped, so it tried random twists around \
         it and pushed the best one that stuck.",
    ),
    (
        "Straight",
        "A step of a plan that is one straight push between two of its poses (the plan's shortcut, \
         or a push straight to the goal), checked by the exact test all along.",
    ),
    (
        "Repaired",
        "During the search: a twist taken from a cone that the exact test rejected after all, moved \
         further inside the cone until it stuck.",
    ),
    (
        "Rejection-check baseline",
        "The planner motion cones are measured against: instead of computing a cone, it samples \
         random twists and keeps those the exact stick test accepts. The benchmark compares the two \
         planners' success, time and iterations on the same tasks and seeds.",
    ),
    (
        "Grip interval",
        "The grip forces per finger at which one twist's push sticks. More grip helps some pushes and \
         hurts others, so it is a range, possibly open above or empty.",
    ),
    (
        "Cone in focus",
        "In the 3D view one pusher's cone is solid at a time (click its name above the picture, or its \
         cone); the others are faint. On its cap, the directions on the unit sphere, the robust pushes \
         are dark and the not-certain ones hatched purple; dashed arcs are the polyhedral cone's faces. \
         A click on a cone sets the probe just inside it. Keys, once the view has the focus (Tab or a \
         click): arrows move the probe, [ and ] walk it along the rim, Shift+arrows turn the view, + and - \
         zoom, Home resets.",
    ),
];

fn focus_key() -> egui::Id {
    egui::Id::unique("motioncone-glossary-focus")
}

/// Open the glossary at `term` (one of [`TERMS`]) on the next frame: what a
/// term's label elsewhere does when clicked.
pub fn open_at(ctx: &egui::Context, term: &'static str) {
    ctx.data_mut(|d| d.insert_temp(focus_key(), term));
}

/// A label naming `term`'s idea, with `tip` as its tooltip, that opens the
/// glossary at `term` when clicked (the tooltip says so).
pub fn term_label(ui: &mut egui::Ui, text: RichText, tip: &str, term: &'static str) -> egui::Response {
    let r = ui
        .add(egui::Label::new(text).sense(egui::Sense::click()))
        .on_hover_text(format!("{tip} Click: \"{term}\" in the glossary."));
    if r.clicked() {
        open_at(ui.ctx(), term);
    }
    r
}

/// The size of the help windows' text (points): the glossary and Keys are
/// read as pages, so a little above egui's 12.5-point body (issue 28 found
/// it tiny on a phone held at arm's length).
pub const READING_SIZE: f32 = 14.0;

/// Set `ui`'s body, button and monospace text to [`READING_SIZE`].
pub fn reading_text(ui: &mut egui::Ui) {
    use egui::{FontId, TextStyle};
    let styles = &mut ui.style_mut().text_styles;
    styles.insert(TextStyle::Body, FontId::proportional(READING_SIZE));
    styles.insert(TextStyle::Button, FontId::proportional(READING_SIZE));
    styles.insert(TextStyle::Monospace, FontId::monospace(READING_SIZE - 0.5));
}

/// The glossary window, while `open`; its close button clears `open`. A
/// term asked for by [`open_at`] opens it, scrolled to that term and
/// highlighted for the frame it arrives.
pub fn show(ctx: &egui::Context, open: &mut bool) {
    let focus = ctx.data_mut(|d| d.remove_temp::<&'static str>(focus_key()));
    if focus.is_some() {
        *open = true;
    }
    egui::Window::new("Glossary")
        .open(open)
        .collapsible(true)
        .resizable(true)
        .default_width(360.0)
        .default_pos(ctx.content_rect().center_top() + egui::vec2(-180.0, 60.0))
        .vscroll(true)
        .show(ctx, |ui| {
            reading_text(ui);
            for (term, text) in TERMS {
                let mut title = RichText::new(*term).strong();
                if focus == Some(*term) {
                    title = title.color(egui::Color32::from_rgb(170, 20, 140));
                }
                let r = ui.label(title);
                if focus == Some(*term) {
                    r.scroll_to_me(Some(egui::Align::TOP));
                }
                ui.label(*text);
                ui.add_space(4.0);
            }
        });
}
