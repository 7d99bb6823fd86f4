//! The browser build: starts the same `motioncone_viewer::ViewerApp` on the
//! page's `<canvas id="motioncone">`. Nothing else lives here — every view
//! and control is the desktop app's.

#[cfg(target_arch = "wasm32")]
mod start {
    use wasm_bindgen::JsCast as _;
    use wasm_bindgen::prelude::*;

    /// Entry point, run by wasm-bindgen when the module loads.
    #[wasm_bindgen(start)]
    pub fn main() {
        wasm_bindgen_futures::spawn_local(async {
            if let Err(e) = run().await {
                show_error(&format!("motioncone could not start: {e:?}"));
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
        eframe::WebRunner::new()
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(|cc| Ok(Box::new(motioncone_viewer::ViewerApp::new(cc)))),
            )
            .await
    }

    /// Replace the page's loading text with the error, so a failure is read,
    /// not guessed from a blank canvas.
    fn show_error(text: &str) {
        if let Some(el) = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id("status"))
        {
            el.set_text_content(Some(text));
        }
    }
}
