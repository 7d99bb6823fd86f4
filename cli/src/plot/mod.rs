//! `mcone plot`: figures from the command line (DESIGN §6.8), drawn with
//! plotters as PNG (its bitmap backend, encoded by `image`) or SVG, by the
//! output's extension. Every number drawn is the core's: the stick test and
//! the polyhedral cone (`cone.rs`), a plan and its waypoints (`plan.rs`),
//! the classified pushes of the validation experiment (`validation.rs`).
//! Text is set in the Ubuntu Light face egui ships, registered from memory,
//! so no system font library is needed.

mod cone;
mod plan;
mod validation;

use crate::args::PlotCommand;
use crate::output::print_json;
use crate::{Invalid, Outcome};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::ops::Range;
use std::path::Path;

/// Figure size, pixels (PNG) or user units (SVG).
const SIZE: (u32, u32) = (1100, 720);
/// The layout, pixels: the title's band, the margin, the legend's column
/// right of the plot, and the axes' label areas.
const TITLE: u32 = 40;
const MARGIN: u32 = 16;
const LEGEND: u32 = 320;
const YLAB: u32 = 64;
const XLAB: u32 = 48;
/// The plot area's size (pixels): what equal scales on both axes divide.
pub(crate) const PLOT: (f64, f64) = (
    (SIZE.0 - 2 * MARGIN - LEGEND - YLAB) as f64,
    (SIZE.1 - TITLE - 2 * MARGIN - XLAB) as f64,
);

/// Ranges centred on `(cx, cz)` that show at least `w × h` at equal scales
/// on both axes of the plot area.
pub(crate) fn equal_scales(cx: f64, cz: f64, w: f64, h: f64) -> (Range<f64>, Range<f64>) {
    let per_pixel = (w / PLOT.0).max(h / PLOT.1);
    let (hx, hz) = (0.5 * per_pixel * PLOT.0, 0.5 * per_pixel * PLOT.1);
    ((cx - hx)..(cx + hx), (cz - hz)..(cz + hz))
}

/// A chart of `x × z` under `title`, its axes described, the mesh drawn;
/// the legend goes in the column right of it ([`legend`]).
pub(crate) fn chart<'a, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, Shift>,
    title: &str,
    (x, z): (Range<f64>, Range<f64>),
    (x_desc, z_desc): (&str, &str),
) -> Result<ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>, String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.draw_text(
        title,
        &("sans-serif", 22).into_font().color(&BLACK),
        (MARGIN as i32, 10),
    )
    .map_err(e)?;
    let mut chart = ChartBuilder::on(root)
        .margin(MARGIN)
        .margin_top(TITLE + MARGIN)
        .margin_right(MARGIN + LEGEND)
        .x_label_area_size(XLAB)
        .y_label_area_size(YLAB)
        .build_cartesian_2d(x, z)
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(z_desc)
        .axis_desc_style(("sans-serif", 18))
        .label_style(("sans-serif", 15))
        .light_line_style(RGBColor(238, 238, 238))
        .draw()
        .map_err(e)?;
    Ok(chart)
}

/// How a legend entry is marked.
pub(crate) enum Mark {
    /// A filled square.
    Fill(RGBColor),
    /// A filled dot.
    Dot(RGBColor),
    /// A ring.
    Ring(RGBColor),
    /// A line this many pixels wide.
    Line(RGBColor, u32),
    /// A dashed line.
    Dashed(RGBColor),
}

/// The legend, in the column right of the plot: a mark and a label per row.
pub(crate) fn legend<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    items: &[(Mark, String)],
) -> Result<(), String> {
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let x = (SIZE.0 - LEGEND) as i32;
    let font = ("sans-serif", 15).into_font().color(&BLACK);
    for (k, (mark, label)) in items.iter().enumerate() {
        let y = (TITLE + MARGIN) as i32 + 8 + 26 * k as i32;
        match *mark {
            Mark::Fill(c) => root.draw(&Rectangle::new([(x, y - 7), (x + 18, y + 7)], c.filled())),
            Mark::Dot(c) => root.draw(&Circle::new((x + 9, y), 4, c.filled())),
            Mark::Ring(c) => root.draw(&Circle::new((x + 9, y), 4, c.stroke_width(1))),
            Mark::Line(c, w) => root.draw(&PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(w))),
            Mark::Dashed(c) => root
                .draw(&PathElement::new(vec![(x, y), (x + 7, y)], c.stroke_width(2)))
                .and_then(|()| {
                    root.draw(&PathElement::new(
                        vec![(x + 11, y), (x + 18, y)],
                        c.stroke_width(2),
                    ))
                }),
        }
        .map_err(e)?;
        root.draw_text(label, &font, (x + 26, y - 8)).map_err(e)?;
    }
    Ok(())
}

/// The colour of the pusher called `name`: the viewer's (the core's
/// `palette::pusher_color`, by name), so a figure and the screen agree.
pub(crate) fn colour(name: &str) -> RGBColor {
    let [r, g, b] = motioncone_core::palette::pusher_color(name).map(|c| (c * 255.0).round() as u8);
    RGBColor(r, g, b)
}

/// A translucent filled region in data coordinates, for the PNG to paint
/// antialiased itself (plotters' bitmap backend fills polygons without).
pub(crate) struct AreaFill {
    /// One closed ring (holes bridged in, so crossing parity fills it).
    pub ring: Vec<(f64, f64)>,
    /// Its colour and opacity.
    pub colour: RGBColor,
    pub alpha: f64,
}

/// A figure that can be drawn on any backend.
pub(crate) trait Figure {
    /// Draw on `root` (already white) everything but [`Figure::fills`].
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>;
    /// The regions painted over [`Figure::draw`]'s picture: antialiased
    /// into a PNG, as `<path>`s into an SVG (`save`).
    fn fills(&self) -> Vec<AreaFill> {
        Vec::new()
    }
    /// What it shows, one line, for the summary (`--json`: `shows`).
    fn shows(&self) -> String;
    /// The data ranges of its axes (across, up).
    fn axes(&self) -> (Range<f64>, Range<f64>);
}

/// The figure's format, from the name `mcone plot -o` was given.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Format {
    Png,
    Svg,
}

fn format_of(out: &Path) -> Result<Format, Invalid> {
    match out
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("png") => Ok(Format::Png),
        Some("svg") => Ok(Format::Svg),
        _ => Err(Invalid(format!(
            "--out: {}: give a .png or an .svg file",
            out.display()
        ))),
    }
}

/// The font plotters' "sans-serif" names, registered once.
fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The face is egui's own and parses; a failure would only leave
        // text out of the figure.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            epaint_default_fonts::UBUNTU_LIGHT,
        );
    });
}

/// Draw `figure` into `out` (PNG or SVG).
fn save(figure: &impl Figure, format: Format, out: &Path) -> Result<(), Invalid> {
    register_font();
    let cannot = |e: String| Invalid(format!("--out: cannot write {}: {e}", out.display()));
    match format {
        Format::Svg => {
            let mut svg = String::new();
            {
                let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
                root.fill(&WHITE).map_err(|e| cannot(e.to_string()))?;
                figure.draw(&root).map_err(cannot)?;
                root.present().map_err(|e| cannot(e.to_string()))?;
            }
            let paths = svg_paths(&figure.fills(), figure.axes());
            if let Some(end) = svg.rfind("</svg>") {
                svg.insert_str(end, &paths);
            }
            std::fs::write(out, svg).map_err(|e| cannot(e.to_string()))
        }
        Format::Png => {
            let mut rgb = vec![0u8; (SIZE.0 * SIZE.1 * 3) as usize];
            {
                let root = BitMapBackend::with_buffer(&mut rgb, SIZE).into_drawing_area();
                root.fill(&WHITE).map_err(|e| cannot(e.to_string()))?;
                figure.draw(&root).map_err(cannot)?;
                root.present().map_err(|e| cannot(e.to_string()))?;
            }
            // Over the grid, as the SVG's paths lie over it.
            let (x, z) = figure.axes();
            for f in figure.fills() {
                paint_fill(&mut rgb, &f, (&x, &z));
            }
            image::save_buffer(out, &rgb, SIZE.0, SIZE.1, image::ColorType::Rgb8)
                .map_err(|e| cannot(e.to_string()))
        }
    }
}

/// A fill's ring in the figure's pixels (the plot area's mapping of its
/// data coordinates), unrounded.
fn to_pixels(fill: &AreaFill, (x, z): (&Range<f64>, &Range<f64>)) -> Vec<(f64, f64)> {
    let (left, top) = (f64::from(MARGIN + YLAB), f64::from(TITLE + MARGIN));
    let px = |u: f64| left + (u - x.start) / (x.end - x.start) * PLOT.0;
    let py = |v: f64| top + (z.end - v) / (z.end - z.start) * PLOT.1;
    fill.ring.iter().map(|&(u, v)| (px(u), py(v))).collect()
}

/// The fills as SVG `<path>`s over the figure (as the PNG paints them),
/// clipped to the plot area, at a hundredth of a pixel: plotters' SVG
/// backend rounds every point to whole pixels, which would put the exact
/// boundary up to half a pixel off.
fn svg_paths(fills: &[AreaFill], (x, z): (Range<f64>, Range<f64>)) -> String {
    use std::fmt::Write as _;
    if fills.is_empty() {
        return String::new();
    }
    let (left, top) = (MARGIN + YLAB, TITLE + MARGIN);
    let mut out = format!(
        "<clipPath id=\"plot-area\"><rect x=\"{left}\" y=\"{top}\" width=\"{}\" height=\"{}\"/></clipPath>\n",
        PLOT.0, PLOT.1
    );
    for f in fills {
        let mut d = String::new();
        for (k, (u, v)) in to_pixels(f, (&x, &z)).into_iter().enumerate() {
            let _ = write!(d, "{}{u:.2},{v:.2} ", if k == 0 { "M" } else { "L" });
        }
        let c = f.colour;
        let _ = writeln!(
            out,
            "<path clip-path=\"url(#plot-area)\" fill-rule=\"evenodd\" fill=\"#{:02X}{:02X}{:02X}\" opacity=\"{}\" d=\"{d}Z\"/>",
            c.0, c.1, c.2, f.alpha
        );
    }
    out
}

/// Sub-scanlines per pixel row of [`paint_fill`]: 4, so an edge's coverage
/// is exact across and in quarters down.
const SUBROWS: usize = 4;

/// Paint `fill` into the RGB buffer of the figure, clipped to the plot
/// area, each pixel blended by the share of it the ring covers (crossing
/// parity on [`SUBROWS`] lines per row, exact spans along each). By hand:
/// plotters' bitmap backend fills without antialiasing, and a coverage
/// scanline is all this needs of a rasterizer crate.
fn paint_fill(rgb: &mut [u8], fill: &AreaFill, axes: (&Range<f64>, &Range<f64>)) {
    let (left, top) = (f64::from(MARGIN + YLAB), f64::from(TITLE + MARGIN));
    let ring = to_pixels(fill, axes);
    let (x0, x1) = (left, left + PLOT.0);
    let (row0, row1) = (top as usize, (top + PLOT.1).ceil() as usize);
    let width = SIZE.0 as usize;
    let mut cover = vec![0.0f64; width];
    for row in row0..row1.min(SIZE.1 as usize) {
        cover.iter_mut().for_each(|c| *c = 0.0);
        for k in 0..SUBROWS {
            let y = row as f64 + (k as f64 + 0.5) / SUBROWS as f64;
            let mut xs: Vec<f64> = Vec::new();
            for i in 0..ring.len() {
                let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
                if (a.1 > y) != (b.1 > y) {
                    xs.push(a.0 + (y - a.1) / (b.1 - a.1) * (b.0 - a.0));
                }
            }
            xs.sort_by(f64::total_cmp);
            for span in xs.chunks_exact(2) {
                let (s, e) = (span[0].clamp(x0, x1), span[1].clamp(x0, x1));
                let mut c = s;
                while c < e {
                    let pixel = c.floor();
                    let next = (pixel + 1.0).min(e);
                    if let Some(slot) = cover.get_mut(pixel as usize) {
                        *slot += (next - c) / SUBROWS as f64;
                    }
                    c = next;
                }
            }
        }
        for (col, c) in cover.iter().enumerate().filter(|(_, c)| **c > 0.0) {
            let a = fill.alpha * c.min(1.0);
            let at = 3 * (row * width + col);
            for (ch, target) in [fill.colour.0, fill.colour.1, fill.colour.2]
                .into_iter()
                .enumerate()
            {
                let old = f64::from(rgb[at + ch]);
                rgb[at + ch] = (old + a * (f64::from(target) - old)).round() as u8;
            }
        }
    }
}

/// `mcone plot …`. The output's name is checked before any work.
pub fn run(c: &PlotCommand) -> Result<Outcome, Invalid> {
    match c {
        PlotCommand::Cone(a) => {
            let format = format_of(&a.out.out)?;
            render(&cone::ConeSlice::new(a)?, format, &a.out.out, a.common.json)
        }
        PlotCommand::Plan(a) => {
            let format = format_of(&a.out.out)?;
            render(&plan::PlanFigure::new(a)?, format, &a.out.out, a.json)
        }
        PlotCommand::Validation(a) => {
            let format = format_of(&a.out.out)?;
            render(&validation::Scatter::new(a)?, format, &a.out.out, a.common.json)
        }
    }
}

/// Write `figure` to `out` and say what it shows (`json`: as a document).
fn render(figure: &impl Figure, format: Format, out: &Path, json: bool) -> Result<Outcome, Invalid> {
    save(figure, format, out)?;
    let (shows, axes) = (figure.shows(), figure.axes());
    if json {
        // Where the plot area is and what it spans, so a script can find a
        // data point's pixel (or overlay its own).
        let left = MARGIN + YLAB;
        let top = TITLE + MARGIN;
        print_json(&serde_json::json!({
            "written": out.display().to_string(),
            "shows": shows,
            "size": [SIZE.0, SIZE.1],
            "plot_area": [left, top, left + PLOT.0 as u32, top + PLOT.1 as u32],
            "x_range": [axes.0.start, axes.0.end],
            "y_range": [axes.1.start, axes.1.end],
        }))?;
    } else {
        out!("{shows}; written to {}", out.display());
    }
    Ok(Outcome::Done)
}
