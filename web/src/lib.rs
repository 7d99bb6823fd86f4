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
    use super::explain;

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
