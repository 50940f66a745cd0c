//! Loads a leaderboard page in a real headless browser (Chromium, installed by
//! `scripts/setup.sh`) and reports what it rendered: every inline SVG plot with the text the
//! browser laid out, and every image with whether it decoded.

use std::path::Path;
use std::process::Command;

/// One inline SVG plot as the browser laid it out.
#[derive(Debug, serde::Deserialize)]
pub struct RenderedPlot {
    /// Rendered width in CSS pixels.
    pub width: f64,
    /// The text of its `<text>` elements.
    pub texts: Vec<String>,
    /// How many of them the browser gave no width (text not rendered).
    pub unrendered: usize,
}

/// One `<img>`: its `src` and the decoded width (0 = missing or broken).
#[derive(Debug, serde::Deserialize)]
pub struct RenderedImage {
    /// The `src` attribute.
    pub src: String,
    /// `naturalWidth` after loading.
    pub width: u32,
}

/// What the browser found in the page.
#[derive(Debug, serde::Deserialize)]
pub struct RenderedPage {
    /// The plots, in page order.
    pub plots: Vec<RenderedPlot>,
    /// The images, in page order.
    pub images: Vec<RenderedImage>,
}

const PROBE: &str = r#"<!doctype html><html><body><pre id="out">pending</pre>
<iframe id="page" src="index.html" width="1200" height="900"></iframe>
<script>
document.getElementById('page').addEventListener('load', () => {
  const d = document.getElementById('page').contentDocument;
  const plots = [...d.querySelectorAll('figure.plot svg')].map(s => {
    const texts = [...s.querySelectorAll('text')];
    return {
      width: s.getBoundingClientRect().width,
      texts: texts.map(t => t.textContent.trim()),
      unrendered: texts.filter(t => t.textContent.trim() && !(t.getComputedTextLength() > 0)).length,
    };
  });
  const images = [...d.images].map(i => ({src: i.getAttribute('src'), width: i.naturalWidth}));
  document.getElementById('out').textContent = JSON.stringify({plots, images});
});
</script></body></html>"#;

/// Opens `dir/index.html` in headless Chromium and returns what it rendered.
pub fn render(dir: &Path) -> RenderedPage {
    let probe = dir.join("browser-probe.html");
    std::fs::write(&probe, PROBE).unwrap();
    let profile = dir.join("browser-profile");
    let out = Command::new("chromium")
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--allow-file-access-from-files",
            "--virtual-time-budget=20000",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg("--dump-dom")
        .arg(format!("file://{}", probe.display()))
        .output()
        .unwrap_or_else(|e| {
            panic!("cannot start Chromium ({e}): run scripts/setup.sh, which installs the Debian package chromium")
        });
    let dom = String::from_utf8_lossy(&out.stdout);
    let json = dom
        .split("<pre id=\"out\">")
        .nth(1)
        .and_then(|s| s.split("</pre>").next())
        .unwrap_or_else(|| {
            panic!(
                "Chromium printed no page: {}",
                String::from_utf8_lossy(&out.stderr)
            )
        });
    let json = json
        .replace("&quot;", "\"")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&");
    serde_json::from_str(&json).unwrap_or_else(|e| panic!("the page did not load ({e}): {json}"))
}

/// Files under `dir` (recursively) ending in `ext`.
fn count_files(dir: &Path, ext: &str) -> usize {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return 0;
    };
    entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .map(|p| {
            if p.is_dir() {
                count_files(&p, ext)
            } else {
                usize::from(p.extension().is_some_and(|x| x == ext))
            }
        })
        .sum()
}

/// Asserts that the browser shows every plot of `dir/plots` with its text rendered (axis
/// titles among it) and decodes every GIF of `dir/rollouts`.
pub fn assert_page_renders(dir: &Path) {
    let page = render(dir);
    assert_eq!(
        page.plots.len(),
        count_files(&dir.join("plots"), "svg"),
        "every plot is on the page: {page:?}"
    );
    assert!(!page.plots.is_empty());
    for p in &page.plots {
        assert!(p.width > 100.0, "plot drawn: {p:?}");
        assert_eq!(p.unrendered, 0, "every label rendered: {p:?}");
        assert!(
            p.texts
                .iter()
                .any(|t| t == "IoU with the final goal" || t == "steps planned (all trials)"),
            "an axis title: {p:?}"
        );
    }
    let gifs: Vec<&RenderedImage> = page
        .images
        .iter()
        .filter(|i| i.src.ends_with(".gif"))
        .collect();
    assert_eq!(
        gifs.len(),
        count_files(&dir.join("rollouts"), "gif"),
        "every GIF is on the page"
    );
    for g in gifs {
        assert!(g.width > 0, "{} decoded", g.src);
    }
}
