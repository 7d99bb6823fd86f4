//! The browser build: starts the same `motioncone_viewer::ViewerApp` on the
//! page's `<canvas id="motioncone">`. Every view and control is the desktop
//! app's; the two things added here are how many canvas pixels a point is
//! ([`fit`]) and who paints the panels' background (the canvas's clear, see
//! below).
//!
//! eframe takes egui's pixels per point from `devicePixelRatio` and the
//! canvas's backing size from `ResizeObserver`'s
//! `devicePixelContentBoxSize`. Where the two disagree (Chromium's device
//! emulation scales the first and not the second), the layout came out in
//! half the CSS size, drawn twice as large, and taps landed at twice their
//! place. So each frame the ratio is read off the canvas itself: its
//! backing width over its CSS width.
//!
//! Where the browser has no GPU it draws WebGL2 on a software rasteriser
//! (SwiftShader), and each of egui's pixels costs: filling the panels'
//! background, the whole canvas, took half of every frame there
//! (docs/BENCHMARKS.md, 2026-12-24, issue 28 item 13). So the panels are
//! drawn transparent and the frame's clear, which costs next to nothing,
//! is their colour: the same picture.

#[cfg(target_arch = "wasm32")]
mod start {
    use eframe::egui;
    use wasm_bindgen::JsCast as _;
    use wasm_bindgen::prelude::*;

    /// Entry point, run by wasm-bindgen when the module loads.
    #[wasm_bindgen(start)]
    pub fn main() {
        wasm_bindgen_futures::spawn_local(async {
            match run().await {
                Ok(()) => {
                    if let Some(el) = status() {
                        el.remove();
                    }
                }
                Err(e) => show_error(&super::explain(&format!("{e:?}"))),
            }
        });
    }

    async fn run() -> Result<(), JsValue> {
        let document = web_sys::window()
            .and_then(|w| w.document())
            .ok_or("no document")?;
        let canvas = document
            .get_element_by_id("motioncone")
            .ok_or("no <canvas id=\"motioncone\">")?
            .dyn_into::<web_sys::HtmlCanvasElement>()?;
        let fitted = canvas.clone();
        eframe::WebRunner::new()
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(move |cc| {
                    let app = motioncone_viewer::ViewerApp::new(cc);
                    // After the app set its theme: that theme's panel colour.
                    let panel_fill = cc.egui_ctx.global_style().visuals.panel_fill;
                    cc.egui_ctx
                        .all_styles_mut(|s| s.visuals.panel_fill = egui::Color32::TRANSPARENT);
                    Ok(Box::new(Fitted {
                        app,
                        canvas: fitted,
                        panel_fill,
                    }))
                }),
            )
            .await
    }

    /// The app, with egui's pixels per point taken from the canvas and its
    /// panels' background painted by the frame's clear.
    struct Fitted {
        app: motioncone_viewer::ViewerApp,
        canvas: web_sys::HtmlCanvasElement,
        /// The panels' colour, which their frames no longer fill.
        panel_fill: egui::Color32,
    }

    impl eframe::App for Fitted {
        /// Before each frame: the points egui lays out in are CSS pixels,
        /// `backing / css` canvas pixels each (eframe has already put the
        /// pointer's and fingers' positions in CSS pixels, its zoom factor
        /// being 1).
        fn raw_input_hook(&mut self, _ctx: &egui::Context, raw: &mut egui::RawInput) {
            let css = self.canvas.get_bounding_client_rect();
            let backing = [self.canvas.width() as f32, self.canvas.height() as f32];
            if let Some((ppp, size)) = super::fit(backing, css.width() as f32) {
                raw.viewports
                    .entry(egui::ViewportId::ROOT)
                    .or_default()
                    .native_pixels_per_point = Some(ppp);
                raw.screen_rect = Some(egui::Rect::from_min_size(egui::Pos2::ZERO, size.into()));
            }
        }

        /// The panels' colour (gamma-encoded, as egui's painter expects):
        /// the panels cover the canvas, so the clear is their background.
        fn clear_color(&self, _visuals: &egui::Visuals) -> [f32; 4] {
            self.panel_fill.to_normalized_gamma_f32()
        }

        fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
            // The panels' frames fill nothing, but what is drawn in them
            // still learns their colour from the stack of frames around it
            // (a scroll area's fade at its edges blends into it): a frame
            // of that colour around the whole app, in name only.
            let behind = egui::UiStackInfo::new(egui::UiKind::Frame)
                .with_frame(egui::Frame::new().fill(self.panel_fill));
            ui.scope_builder(egui::UiBuilder::new().ui_stack_info(behind), |ui| {
                self.app.ui(ui, frame);
            });
        }
    }

    /// Replace the page's loading text with the error, so a failure is read,
    /// not guessed from a blank canvas.
    fn show_error(text: &str) {
        if let Some(el) = status() {
            el.set_text_content(Some(text));
        }
    }

    /// The page's status line (`Loading motioncone…`), while it is there.
    fn status() -> Option<web_sys::Element> {
        web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id("status"))
    }
}

/// egui's pixels per point for a canvas whose backing store is `backing`
/// pixels (width, height) and whose box is `css_width` CSS pixels wide,
/// with the size in points that makes: the backing width over the CSS
/// width, so that a point is a CSS pixel whatever `devicePixelRatio` says.
/// `None` before the canvas is laid out (a zero size), when eframe's own
/// figure stands.
pub fn fit(backing: [f32; 2], css_width: f32) -> Option<(f32, [f32; 2])> {
    let ppp = backing[0] / css_width;
    (backing[0] >= 1.0 && backing[1] >= 1.0 && ppp.is_finite() && ppp > 0.0)
        .then(|| (ppp, [backing[0] / ppp, backing[1] / ppp]))
}

/// What the page says when the app could not start, from eframe's error:
/// in words, and what to do, where the browser gave this page no GPU
/// (neither a WebGPU adapter nor a WebGL2 context: a blocklisted GPU,
/// hardware acceleration turned off); eframe's own words otherwise.
pub fn explain(error: &str) -> String {
    let lower = error.to_lowercase();
    let no_gpu = ["adapter", "webgl", "webgpu", "surface", "context"]
        .iter()
        .any(|w| lower.contains(w));
    if no_gpu {
        format!(
            "motioncone needs WebGPU or WebGL2 to draw, and this browser offers neither to this page \
             (its GPU may be blocklisted, or hardware acceleration is turned off). Turn hardware \
             acceleration on (Chrome: Settings → System; Firefox: Settings → Performance), or try \
             another browser. The desktop app (cargo run --release) and the mcone command-line tool \
             need no GPU. (The browser said: {error})"
        )
    } else {
        format!("motioncone could not start: {error}")
    }
}

#[cfg(test)]
mod tests {
    use super::{explain, fit};

    /// A point is a CSS pixel: at ratio 1, at ratio 2, and where the backing
    /// store is not scaled with `devicePixelRatio` (the emulation's
    /// mismatch) alike; nothing before the canvas is laid out.
    #[test]
    fn a_point_is_a_css_pixel_whatever_the_ratio() {
        assert_eq!(fit([1500.0, 900.0], 1500.0), Some((1.0, [1500.0, 900.0])));
        assert_eq!(fit([3000.0, 1800.0], 1500.0), Some((2.0, [1500.0, 900.0])));
        // devicePixelRatio 2, but a backing store of the CSS size: points
        // are still CSS pixels, drawn one pixel each (not the layout in
        // 195 × 422 points eframe made of it).
        assert_eq!(fit([390.0, 844.0], 390.0), Some((1.0, [390.0, 844.0])));
        let (ppp, [w, h]) = fit([1170.0, 2532.0], 390.0).expect("laid out");
        assert!((ppp - 3.0).abs() < 1e-6 && (w - 390.0).abs() < 1e-3 && (h - 844.0).abs() < 1e-3);
        assert_eq!(fit([0.0, 0.0], 0.0), None);
        assert_eq!(fit([300.0, 150.0], 0.0), None);
    }

    #[test]
    fn no_gpu_is_said_in_words_with_what_to_do() {
        for e in [
            "JsValue(\"Failed to create wgpu adapter, no suitable adapter found.\")",
            "JsValue(Error: Failed to get WebGL2 context)",
        ] {
            let m = explain(e);
            assert!(
                m.contains("neither") && m.contains("hardware acceleration"),
                "{m}"
            );
            assert!(m.ends_with(&format!("(The browser said: {e})")), "{m}");
        }
        assert_eq!(
            explain("out of memory"),
            "motioncone could not start: out of memory"
        );
    }
}
