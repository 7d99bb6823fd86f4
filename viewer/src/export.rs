//! Saving what the user made: the plan as JSON and the window as PNG. On the
//! desktop files go to the working directory (the status line says where).

/// Write `json` to `name`; returns a message for the status line.
pub fn save_json(name: &str, json: &serde_json::Value) -> String {
    match serde_json::to_string_pretty(json) {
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
fn save(name: &str, _bytes: &[u8]) -> String {
    format!("saving {name} is not available in the browser build yet")
}
