//! Saving what the user made: the plan as JSON and the window as PNG. On the
//! desktop the file goes where the save dialog said (`files`); in the
//! browser it is a download. Each returns the sentence the status line shows,
//! so every export is confirmed (or its failure explained).

/// What is being saved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SaveKind {
    /// The scenario as TOML.
    Toml,
    /// The window as a PNG picture.
    Png,
    /// The plan as `mcone plan --json`'s document.
    PlanJson,
}

impl SaveKind {
    /// The file name extension, without the dot.
    pub fn extension(self) -> &'static str {
        match self {
            Self::Toml => "toml",
            Self::Png => "png",
            Self::PlanJson => "json",
        }
    }

    /// What the status line calls this save.
    pub fn what(self) -> &'static str {
        match self {
            Self::Toml => "Save as TOML",
            Self::Png => "Export PNG",
            Self::PlanJson => "Export plan JSON",
        }
    }
}

/// `doc` as pretty JSON.
pub fn json_bytes<T: serde::Serialize>(doc: &T) -> Result<Vec<u8>, String> {
    serde_json::to_string_pretty(doc)
        .map(String::into_bytes)
        .map_err(|e| e.to_string())
}

/// `image` encoded as PNG.
pub fn png_bytes(image: &egui::ColorImage) -> Result<Vec<u8>, String> {
    let [w, h] = image.size;
    let rgba = image::RgbaImage::from_raw(w as u32, h as u32, image.as_raw().to_vec())
        .ok_or("the screenshot has the wrong size")?;
    let mut png = Vec::new();
    rgba.write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .map_err(|e| e.to_string())?;
    Ok(png)
}

/// Write `bytes` to `path`; the status line's sentence, `Err` when it
/// could not be written.
#[cfg(not(target_arch = "wasm32"))]
pub fn write_file(path: &std::path::Path, bytes: Result<Vec<u8>, String>) -> Result<String, String> {
    match bytes.and_then(|b| std::fs::write(path, b).map_err(|e| e.to_string())) {
        Ok(()) => Ok(format!("saved {}", path.display())),
        Err(e) => Err(format!("could not write {}: {e}", path.display())),
    }
}

/// Offer `bytes` as a download named `name`; the status line's sentence.
#[cfg(target_arch = "wasm32")]
pub fn download(name: &str, bytes: Result<Vec<u8>, String>) -> String {
    match bytes
        .map_err(|e| wasm_bindgen::JsValue::from_str(&e))
        .and_then(|b| offer(name, &b))
    {
        Ok(()) => format!("downloaded {name}"),
        Err(e) => format!("could not download {name}: {e:?}"),
    }
}

/// A temporary object URL clicked as a download link.
#[cfg(target_arch = "wasm32")]
fn offer(name: &str, bytes: &[u8]) -> Result<(), wasm_bindgen::JsValue> {
    use wasm_bindgen::JsCast as _;
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let blob = web_sys::Blob::new_with_u8_array_sequence(&parts)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob)?;
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    let a = document
        .create_element("a")?
        .dyn_into::<web_sys::HtmlAnchorElement>()?;
    a.set_href(&url);
    a.set_download(name);
    a.click();
    // The browser fetches the blob after the click returns: revoking the URL
    // at once made the download fail now and then, so let it go a minute later.
    let revoke = wasm_bindgen::closure::Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    web_sys::window()
        .ok_or("no window")?
        .set_timeout_with_callback_and_timeout_and_arguments_0(revoke.unchecked_ref(), 60_000)?;
    Ok(())
}
