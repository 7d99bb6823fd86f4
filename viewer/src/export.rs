//! Saving what the user made: the plan as JSON and the window as PNG. On the
//! desktop files go to the working directory (the status line says where);
//! in the browser they are downloads.

/// Write `doc` as pretty JSON to `name`; returns a message for the status line.
pub fn save_json<T: serde::Serialize>(name: &str, doc: &T) -> String {
    match serde_json::to_string_pretty(doc) {
        Ok(text) => save(name, text.as_bytes()),
        Err(e) => format!("could not write {name}: {e}"),
    }
}

/// Encode `image` as PNG into `name`; returns a message for the status line.
pub fn save_png(name: &str, image: &egui::ColorImage) -> String {
    let [w, h] = image.size;
    let Some(rgba) = image::RgbaImage::from_raw(w as u32, h as u32, image.as_raw().to_vec()) else {
        return format!("could not write {name}: the screenshot has the wrong size");
    };
    let mut png = Vec::new();
    match rgba.write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png) {
        Ok(()) => save(name, &png),
        Err(e) => format!("could not write {name}: {e}"),
    }
}

#[cfg(not(target_arch = "wasm32"))]
fn save(name: &str, bytes: &[u8]) -> String {
    let path = std::env::current_dir()
        .map(|d| d.join(name))
        .unwrap_or_else(|_| name.into());
    match std::fs::write(&path, bytes) {
        Ok(()) => format!("saved {}", path.display()),
        Err(e) => format!("could not write {}: {e}", path.display()),
    }
}

#[cfg(target_arch = "wasm32")]
fn save(name: &str, bytes: &[u8]) -> String {
    match download(name, bytes) {
        Ok(()) => format!("downloaded {name}"),
        Err(e) => format!("could not download {name}: {e:?}"),
    }
}

/// Offer `bytes` as a download named `name` (a temporary object URL).
#[cfg(target_arch = "wasm32")]
fn download(name: &str, bytes: &[u8]) -> Result<(), wasm_bindgen::JsValue> {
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
    web_sys::Url::revoke_object_url(&url)
}
