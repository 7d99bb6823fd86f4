//! Where files come from and go: the Open… button and the exports' save
//! location. On the desktop both are the system's file dialogs (`rfd`, over
//! the desktop portal, so no GTK is linked); in the browser Open… is a file
//! picker (`<input type="file">`, read asynchronously) and exports are
//! downloads, whose location the browser asks for.
//!
//! The dialogs sit behind [`Dialogs`] so tests can answer them without a
//! window: a dialog that blocks a headless test would hang it.

use std::path::{Path, PathBuf};

/// A dropped or picked file's name and contents (or why they could not be read).
pub type Arrival = (String, Result<Vec<u8>, String>);

/// The file dialogs the app asks.
pub trait Dialogs {
    /// Where to save a file, proposing `suggested` (a folder and a name,
    /// with `extension`, no dot); `None` when cancelled or when no dialog
    /// could be shown ([`Dialogs::unavailable`]). A dialog asks before it
    /// replaces a file; where there is none the app asks itself
    /// (`ui::save_window`).
    fn save_path(&mut self, suggested: &Path, extension: &str) -> Option<PathBuf>;
    /// A scenario file to open; `None` when cancelled.
    fn open_path(&mut self) -> Option<PathBuf>;
    /// True when the last dialog could not be shown at all (no desktop
    /// portal), as opposed to cancelled by the user.
    fn unavailable(&self) -> bool {
        false
    }
}

/// The system's dialogs (desktop).
#[cfg(not(target_arch = "wasm32"))]
#[derive(Debug, Default)]
pub struct SystemDialogs {
    unavailable: bool,
}

/// A dialog that returns sooner than this without a file was never shown:
/// no person cancels a file dialog in a tenth of a second.
#[cfg(not(target_arch = "wasm32"))]
const NEVER_SHOWN: std::time::Duration = std::time::Duration::from_millis(100);

#[cfg(not(target_arch = "wasm32"))]
impl SystemDialogs {
    /// Run `dialog`, noting whether it could be shown at all.
    fn ask(&mut self, dialog: impl FnOnce() -> Option<PathBuf>) -> Option<PathBuf> {
        let t0 = std::time::Instant::now();
        let answer = dialog();
        self.unavailable = answer.is_none() && t0.elapsed() < NEVER_SHOWN;
        answer
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl Dialogs for SystemDialogs {
    fn save_path(&mut self, suggested: &Path, extension: &str) -> Option<PathBuf> {
        let name = suggested
            .file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
        let mut d = rfd::FileDialog::new()
            .set_file_name(name)
            .add_filter(extension.to_uppercase(), &[extension]);
        if let Some(dir) = suggested.parent().filter(|d| d.is_dir()) {
            d = d.set_directory(dir);
        }
        // The portal's dialog confirms before it replaces a file. Without a
        // portal there is none: the app's Save window asks instead.
        self.ask(|| d.save_file())
    }

    fn open_path(&mut self) -> Option<PathBuf> {
        self.ask(|| {
            rfd::FileDialog::new()
                .add_filter(
                    "scenario (TOML), drawing (SVG, DXF) or run (JSON)",
                    &["toml", "svg", "dxf", "json"],
                )
                .pick_file()
        })
    }

    fn unavailable(&self) -> bool {
        self.unavailable
    }
}

/// Dialogs that answer from a script (tests): each call takes the next
/// answer, `None` meaning "cancelled".
#[derive(Debug, Default)]
pub struct ScriptedDialogs {
    /// Answers to [`Dialogs::save_path`], in order.
    pub saves: Vec<Option<PathBuf>>,
    /// Answers to [`Dialogs::open_path`], in order.
    pub opens: Vec<Option<PathBuf>>,
    /// Play a machine without a desktop portal: no dialog can be shown.
    pub unavailable: bool,
}

impl Dialogs for ScriptedDialogs {
    fn save_path(&mut self, _: &Path, _: &str) -> Option<PathBuf> {
        (!self.saves.is_empty()).then(|| self.saves.remove(0)).flatten()
    }

    fn open_path(&mut self) -> Option<PathBuf> {
        (!self.opens.is_empty()).then(|| self.opens.remove(0)).flatten()
    }

    fn unavailable(&self) -> bool {
        self.unavailable
    }
}

/// Read a scenario file the user chose: its name (for messages) and text,
/// or the core's `file: cannot read: reason` when it cannot be read.
#[cfg(not(target_arch = "wasm32"))]
pub fn read_scenario(path: &Path) -> Result<(String, String), motioncone_core::ScenarioError> {
    let text = motioncone_core::scenario::read_text(path)?;
    Ok((path.display().to_string(), text))
}

/// Ask the browser for a `.toml` file (or a drawing, or a run's `.json`); its name and bytes land in
/// `arrivals` once read (the app loads them like a dropped file).
#[cfg(target_arch = "wasm32")]
pub fn pick_in_browser(
    arrivals: std::sync::Arc<std::sync::Mutex<Vec<Arrival>>>,
    ctx: egui::Context,
) -> Result<(), wasm_bindgen::JsValue> {
    use wasm_bindgen::JsCast as _;
    use wasm_bindgen::closure::Closure;
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    let input = document
        .create_element("input")?
        .dyn_into::<web_sys::HtmlInputElement>()?;
    input.set_type("file");
    input.set_accept(".toml,.svg,.dxf,.json");
    let picked = input.clone();
    let on_change = Closure::once(move || {
        let Some(file) = picked.files().and_then(|f| f.get(0)) else {
            return;
        };
        let name = file.name();
        wasm_bindgen_futures::spawn_local(async move {
            let bytes = wasm_bindgen_futures::JsFuture::from(file.array_buffer())
                .await
                .map(|b| js_sys::Uint8Array::new(&b).to_vec())
                .map_err(|e| format!("{e:?}"));
            if let Ok(mut a) = arrivals.lock() {
                a.push((name, bytes));
            }
            ctx.request_repaint();
        });
    });
    input.set_onchange(Some(on_change.as_ref().unchecked_ref()));
    // The input lives as long as the page may call back into it.
    on_change.forget();
    input.click();
    Ok(())
}
