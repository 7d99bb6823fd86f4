//! `motioncone`: the interactive viewer (what `cargo run --release` opens),
//! on the T-shape regrasp by default.

fn main() -> eframe::Result {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("motioncone")
            .with_inner_size([1500.0, 900.0])
            .with_drag_and_drop(true),
        ..Default::default()
    };
    eframe::run_native(
        "motioncone",
        options,
        Box::new(|cc| Ok(Box::new(motioncone_viewer::ViewerApp::new(cc)))),
    )
}
