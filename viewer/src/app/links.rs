//! Links in the app: applying a link ([`crate::link`]) to the viewer, the
//! notes naming what a link's keys could not set (the side panel shows
//! them: `ui::share`), *Copy link*'s text on the clipboard and, in the
//! browser, the URL fragment kept equal to what is on screen (read at
//! start and whenever it is edited, written with `history.replaceState`
//! only when the state's string changes).

use super::ViewerApp;
use crate::link::{self, LinkState};
use crate::tables::LINK_FILE;
use crate::ui::controls::set_plane;

impl ViewerApp {
    /// Apply link `text` (a URL fragment or the `--view` string): every key
    /// it sets correctly is applied, and each one it could not is named in
    /// [`ViewerApp::link_notes`], shown at the top of the side panel.
    ///
    /// A link that names a tour step and nothing else (`#tour=4`, typed or
    /// bookmarked) opens the step as the tour sets it up, so that its card
    /// describes what is on screen; a link with state (*Copy link*'s) shows
    /// its own state with the step's card.
    pub fn open_link(&mut self, text: &str) {
        let (state, mut notes) = link::parse(text);
        match state.tour_only() {
            Some(k) => self.tour_go(k),
            None => notes.extend(self.apply_link(&state)),
        }
        self.link_notes = notes;
    }

    /// The desktop's `motioncone FILE --view LINK`: the file `name`
    /// (`text`), seen as the link says. A link that carries a scenario
    /// (`scenario=` or `toml=`, as *Copy link* always writes) replaces the
    /// file, and a note says so; any other applies its view to the file.
    pub fn open_file_with_view(&mut self, name: String, text: String, link: &str) {
        self.open_bytes(name.clone(), Ok(text.into_bytes()));
        let (state, _) = link::parse(link);
        let carried = match (&state.toml, &state.scenario) {
            (Some(_), _) => Some("a scenario of its own".to_string()),
            (None, Some(s)) => Some(format!("scenario {s}")),
            (None, None) => None,
        };
        self.open_link(link);
        match carried {
            Some(what) => self.link_notes.push(format!(
                "the link carries {what}: it replaced {name}, named on the command line"
            )),
            None => self.status.say(format!("opened {name} with the link's view")),
        }
    }

    /// What the last link could not set, one note per key, naming it.
    pub fn link_notes(&self) -> &[String] {
        &self.link_notes
    }

    /// The link to what is on screen now.
    pub fn link(&self) -> String {
        let plan = self.plan.outcome.as_ref().map(|o| link::PlanLink {
            baseline: o.config.propagation != motioncone_core::planner::Propagation::MotionCone,
            seed: o.config.seed,
            budget_ms: self.plan.budget_ms,
            iterations: o.result.iterations,
            robust: o.config.robust.is_some(),
            certain: o.config.certain,
        });
        link::write(
            &self.doc.settings,
            self.doc.tab,
            self.doc.lesson_step,
            plan,
            self.tour.step,
        )
    }

    fn apply_link(&mut self, l: &LinkState) -> Vec<String> {
        let mut notes = Vec::new();
        if let Some(toml) = &l.toml {
            if l.scenario.is_some() {
                notes.push("ignored `scenario`: the link carries its own scenario (`toml`)".into());
            }
            self.open_link_toml(toml);
        } else if let Some(name) = &l.scenario {
            let found = (self.scenarios.iter().enumerate())
                .find(|(_, (n, _))| link::stem(n) == name)
                .map(|(i, (n, t))| (i, n.clone(), t.clone()));
            match found {
                Some((i, n, t)) => {
                    self.doc.selected = i;
                    self.load(&n, &t);
                }
                None => notes.push(format!("ignored `scenario`: no scenario {name:?} here")),
            }
        }
        let s = &mut self.doc.settings;
        if let Some((plane, angle)) = &l.gravity {
            let g = s.file.gravity.as_ref();
            let (now, now_angle) = (
                g.and_then(|g| g.plane.as_deref()).unwrap_or("vertical"),
                g.and_then(|g| g.angle),
            );
            if now != plane || (angle.is_some() && *angle != now_angle) {
                set_plane(s, plane);
                if let (Some(a), Some(gf)) = (angle, s.file.gravity.as_mut())
                    && gf.angle.is_some()
                {
                    gf.angle = Some(*a);
                }
            }
        }
        if let Some(g) = l.grip {
            s.grip = g;
        }
        if let Some(f) = &l.frictions {
            let names: Vec<&str> = s.file.pusher.iter().map(|p| p.name.as_str()).collect();
            if f.len() == 1 + names.len() {
                s.file.grasp.friction = f[0];
                for (p, &v) in s.file.pusher.iter_mut().zip(&f[1..]) {
                    p.friction = v;
                }
            } else {
                notes.push(format!(
                    "ignored `frictions`: {} values, this scenario takes {} (the finger's, then {})",
                    f.len(),
                    1 + names.len(),
                    names.join(", ")
                ));
            }
        }
        if let Some(m) = l.mass {
            s.file.object.mass = m;
        }
        if let Some(r) = l.patch {
            s.file.grasp.patch_radius = r;
        }
        if let Some(p) = l.pose {
            s.pose = p;
        }
        if let Some(p) = l.probe {
            s.probe = p;
        }
        if let Some(w) = l.omega {
            s.slice_omega = w;
        }
        if let Some([f, g, m]) = l.uncertainty {
            crate::ui::controls::set_uncertainty(s, f, g, m);
        }
        if let Some(t) = l.tab {
            self.doc.tab = t;
        }
        if let Some(k) = l.step {
            self.doc.lesson_step = k;
        }
        // The link is the whole state: without `tour`, no tour runs.
        self.tour.show_step(l.tour, &mut self.doc);
        self.edited();
        if let Some(r) = &self.refusal {
            notes.push(format!(
                "the link's settings were refused, kept the scenario's: {}",
                r.error
            ));
        }
        if let Some(p) = l.plan {
            // Re-plan what the link showed: same planner and seed, capped at
            // the run's iterations, so the same plan comes out.
            self.plan.seed = p.seed;
            self.plan.budget_ms = p.budget_ms;
            self.plan.baseline = p.baseline;
            self.plan.robust = p.robust;
            self.plan.certain = p.certain;
            match self.doc.settings.scenario() {
                Ok(sc) => self
                    .plan
                    .start_capped(sc, self.doc.settings.grip, Some(p.iterations)),
                Err(e) => notes.push(format!("ignored `plan`: {e}")),
            }
        }
        notes
    }

    /// A scenario carried whole by a link (`toml=`): shown as the picker's
    /// entry `link`, with no box carried over from before. Refused (or not
    /// readable), the core's message names the file `link` and the default
    /// scenario is drawn, so what is on screen is never the link's guess.
    fn open_link_toml(&mut self, toml: &Result<String, String>) {
        let read = match toml {
            Ok(text) => crate::model::Settings::from_toml(text, LINK_FILE)
                .map(|s| (s, text.clone()))
                .map_err(|e| e.to_string()),
            Err(why) => Err(format!("{LINK_FILE}: toml: {why}")),
        };
        match read {
            Ok((s, text)) => {
                match self.scenarios.iter().position(|(n, _)| n == LINK_FILE) {
                    Some(i) => self.scenarios[i].1.clone_from(&text),
                    None => self.scenarios.push((LINK_FILE.into(), text.clone())),
                }
                self.doc.selected = self
                    .scenarios
                    .iter()
                    .position(|(n, _)| n == LINK_FILE)
                    .unwrap_or(0);
                self.show_settings(s, false, &text, None);
            }
            Err(e) => {
                let (name, text) = crate::assets::SCENARIOS[0];
                self.doc.selected = 0;
                self.load(name, text);
                self.load_error = Some(e);
            }
        }
    }

    /// *Copy link*: the page's address (browser) or the `--view` string
    /// (desktop) on the clipboard, and said on the status line.
    pub(crate) fn copy_link(&mut self, ctx: &egui::Context) {
        let text = self.link();
        #[cfg(target_arch = "wasm32")]
        let text = web_sys::window()
            .and_then(|w| w.location().href().ok())
            .map(|h| format!("{}#{text}", h.split('#').next().unwrap_or_default()))
            .unwrap_or(text);
        ctx.copy_text(text.clone());
        self.status.say(if cfg!(target_arch = "wasm32") {
            "copied the link".into()
        } else {
            format!("copied: motioncone --view '{text}'")
        });
    }

    /// Keep the address bar and the state equal: a fragment edited by hand
    /// (or the one the page opened with) is applied, and the state's link is
    /// written back with `history.replaceState` when it changes.
    #[cfg(target_arch = "wasm32")]
    pub(crate) fn sync_fragment(&mut self) {
        let Some(window) = web_sys::window() else { return };
        let hash = window.location().hash().unwrap_or_default();
        let hash = hash.trim_start_matches('#');
        if self.fragment.as_deref() != Some(hash) {
            if !hash.is_empty() || self.fragment.is_some() {
                self.open_link(hash);
            }
            self.fragment = Some(hash.to_string());
        }
        let now = self.link();
        if self.fragment.as_deref() != Some(now.as_str()) {
            if let Ok(history) = window.history() {
                let _ = history.replace_state_with_url(
                    &wasm_bindgen::JsValue::NULL,
                    "",
                    Some(&format!("#{now}")),
                );
            }
            self.fragment = Some(now);
        }
    }

    /// On the desktop there is no address bar.
    #[cfg(not(target_arch = "wasm32"))]
    pub(crate) fn sync_fragment(&mut self) {}
}
