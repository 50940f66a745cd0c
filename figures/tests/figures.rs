//! A figure written as SVG and PNG carries its titles, legend and band; bad charts are refused
//! with the reason.

use drape_figures::{Axis, Chart, Figure, FigureError, Series, color};

fn chart() -> Chart {
    let points: Vec<(f64, f64)> = (0..=10)
        .map(|x| (x as f64, 0.5 + 0.02 * x as f64))
        .collect();
    let band = points.iter().map(|p| (p.1 - 0.1, p.1 + 0.1)).collect();
    Chart::new(
        "SmoothCloth: IoU over the episode",
        Axis::new("action (0 = start)", 0.0..10.0),
        Axis::new("IoU with the final goal", 0.0..1.0),
    )
    .with(Series::line("mpc:8 (3 trials)", color(0), points).with_band(band))
}

#[test]
fn svg_keeps_every_label_as_text_for_the_browser() {
    let svg = Figure::single(chart(), (800, 400)).to_svg().unwrap();
    for text in [
        "SmoothCloth: IoU over the episode",
        "action (0 = start)",
        "IoU with the final goal",
        "mpc:8 (3 trials)",
        "shaded: 95 % CI",
    ] {
        assert!(svg.contains(text), "{text} missing from the SVG");
    }
    assert!(
        svg.contains("<text") && svg.contains("<polygon"),
        "labels as text, band as polygon"
    );
}

#[test]
fn png_has_the_size_and_draws_the_legend_text() {
    let dir = std::env::temp_dir().join(format!("drape-figures-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let stem = dir.join("iou.v0");
    let svg = Figure::single(chart(), (800, 400)).write(&stem).unwrap();
    assert_eq!(
        std::fs::read_to_string(dir.join("iou.v0.svg")).unwrap(),
        svg
    );
    let png = image::open(dir.join("iou.v0.png")).unwrap().to_rgb8();
    assert_eq!(png.dimensions(), (800, 400));
    // the legend column (right of the plots) holds dark text pixels: the font was drawn
    let dark = png
        .enumerate_pixels()
        .filter(|(x, _, p)| *x > 640 && p.0.iter().all(|c| *c < 80))
        .count();
    assert!(dark > 50, "legend text drawn ({dark} dark pixels)");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_empty_axis_range_or_a_short_band_is_refused_with_the_reason() {
    let bad = Chart::new(
        "flat",
        Axis::new("step", 5.0..5.0),
        Axis::new("loss", 0.0..1.0),
    );
    let err = Figure::single(bad, (400, 300)).to_svg().unwrap_err();
    assert!(matches!(err, FigureError::Invalid { .. }));
    assert!(
        err.to_string().contains("'step'") && err.to_string().contains("low < high"),
        "{err}"
    );
    let short = chart().with(
        Series::line("x", color(1), vec![(0.0, 0.1), (1.0, 0.2)]).with_band(vec![(0.0, 0.2)]),
    );
    let err = Figure::single(short, (400, 300)).to_svg().unwrap_err();
    assert!(err.to_string().contains("1 values for 2 points"), "{err}");
}

#[test]
fn axis_fit_pads_the_values_and_survives_none() {
    let a = Axis::fit("loss", [1.0, 3.0, f64::NAN]);
    assert!((a.range.start - 0.9).abs() < 1e-12 && (a.range.end - 3.1).abs() < 1e-12);
    assert_eq!(Axis::fit("loss", []).range, 0.0..1.0);
    assert_eq!(Axis::fit("loss", [2.0]).range, 1.5..2.5);
}
