//! A terminal progress bar for the library's [`Progress`](drape_agents::Progress) reports.

use drape_agents::Progress;
use indicatif::{ProgressBar, ProgressStyle};

/// An indicatif bar behind the [`Progress`] trait.
pub struct Bar(ProgressBar);

impl Bar {
    /// A hidden bar until `start` sets its length.
    pub fn new() -> Self {
        Self(ProgressBar::new(0))
    }

    /// Prints a line above the bar (plainly when the output is not a terminal).
    pub fn println(&self, line: String) {
        if self.0.is_hidden() {
            println!("{line}");
        } else {
            self.0.println(line);
        }
    }
}

impl Progress for Bar {
    fn start(&self, total: u64, unit: &str) {
        self.0.set_length(total);
        let template = format!(
            "{{elapsed_precise}} [{{bar:40}}] {{pos}}/{{len}} {unit} ({{per_sec}}, eta {{eta}}) {{msg}}"
        );
        if let Ok(style) = ProgressStyle::with_template(&template) {
            self.0.set_style(style.progress_chars("=> "));
        }
    }
    fn advance(&self, n: u64) {
        self.0.inc(n);
    }
    fn message(&self, text: &str) {
        self.0.set_message(text.to_string());
    }
    fn finish(&self) {
        self.0.finish();
    }
}
