//! Progress for the library's [`Progress`](drape_agents::Progress) reports: a bar on a
//! terminal, and plain dated lines in a log (a batch job, `nohup`, output piped to a file),
//! where a bar would print nothing for hours.

use std::sync::Mutex;
use std::time::{Duration, Instant};

use drape_agents::Progress;
use indicatif::{ProgressBar, ProgressStyle};

/// How often a log gets a progress line while work goes on.
const LOG_EVERY: Duration = Duration::from_secs(30);

/// An indicatif bar behind the [`Progress`] trait, or progress lines on stderr when stderr is
/// not a terminal.
pub struct Bar {
    bar: ProgressBar,
    /// `Some` when the bar is hidden (stderr is not a terminal): what the log lines need.
    log: Option<Mutex<LogState>>,
}

/// What a progress line says, and when the last one was written.
struct LogState {
    started: Instant,
    last_line: Option<Instant>,
    unit: String,
    total: u64,
    done: u64,
    /// When the first report of work done came, and how much was done then: the rate (and the
    /// eta) counts from there, so units a resumed run skipped at once do not inflate it.
    rate_from: Option<(Instant, u64)>,
    message: String,
}

impl Bar {
    /// A hidden bar until `start` sets its length.
    pub fn new() -> Self {
        let bar = ProgressBar::new(0);
        let log = bar.is_hidden().then(|| {
            Mutex::new(LogState {
                started: Instant::now(),
                last_line: None,
                unit: String::new(),
                total: 0,
                done: 0,
                rate_from: None,
                message: String::new(),
            })
        });
        Self { bar, log }
    }

    /// Prints a line above the bar (plainly when the output is not a terminal).
    pub fn println(&self, line: String) {
        if self.bar.is_hidden() {
            println!("{line}");
        } else {
            self.bar.println(line);
        }
    }

    /// Updates the log state and writes a line if `force` or [`LOG_EVERY`] has passed.
    fn log(&self, force: bool, update: impl FnOnce(&mut LogState)) {
        let Some(log) = &self.log else { return };
        let Ok(mut state) = log.lock() else { return };
        update(&mut state);
        let now = Instant::now();
        let due = state
            .last_line
            .is_none_or(|t| now.duration_since(t) >= LOG_EVERY);
        if force || due {
            state.last_line = Some(now);
            eprintln!("{}", state.line(now));
        }
    }
}

impl LogState {
    /// `[progress] 12/63 shards (19 %), 4m12s elapsed, eta 17m40s: loss 1.23` at `now`.
    fn line(&self, now: Instant) -> String {
        let mut line = format!("[progress] {}/{} {}", self.done, self.total, self.unit);
        if self.total > 0 {
            line += &format!(" ({:.0} %)", 100.0 * self.done as f64 / self.total as f64);
        }
        line += &format!(", {} elapsed", clock(now.duration_since(self.started)));
        if let Some((since, from)) = self.rate_from
            && self.done > from
            && self.done < self.total
        {
            let per_unit = now.duration_since(since).div_f64((self.done - from) as f64);
            line += &format!(
                ", eta {}",
                clock(per_unit.mul_f64((self.total - self.done) as f64))
            );
        }
        if !self.message.is_empty() {
            line += &format!(": {}", self.message);
        }
        line
    }
}

/// `1h02m`, `4m12s` or `9s`.
fn clock(d: Duration) -> String {
    let s = d.as_secs();
    match (s / 3600, s / 60 % 60, s % 60) {
        (0, 0, s) => format!("{s}s"),
        (0, m, s) => format!("{m}m{s:02}s"),
        (h, m, _) => format!("{h}h{m:02}m"),
    }
}

impl Progress for Bar {
    fn start(&self, total: u64, unit: &str) {
        self.bar.set_length(total);
        let template = format!(
            "{{elapsed_precise}} [{{bar:40}}] {{pos}}/{{len}} {unit} ({{per_sec}}, eta {{eta}}) {{msg}}"
        );
        if let Ok(style) = ProgressStyle::with_template(&template) {
            self.bar.set_style(style.progress_chars("=> "));
        }
        self.log(true, |s| {
            s.total = total;
            s.unit = unit.to_string();
        });
    }
    fn advance(&self, n: u64) {
        self.bar.inc(n);
        self.log(false, |s| {
            s.done += n;
            s.rate_from.get_or_insert((Instant::now(), s.done));
        });
    }
    fn message(&self, text: &str) {
        self.bar.set_message(text.to_string());
        self.log(false, |s| s.message = text.to_string());
    }
    fn finish(&self) {
        self.bar.finish();
        self.log(true, |_| {});
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `done` of `total` after `elapsed`, the first `first` of them done at once (resumed).
    fn at(done: u64, total: u64, first: u64, elapsed: u64, message: &str) -> String {
        let started = Instant::now();
        let state = LogState {
            started,
            last_line: None,
            unit: "shards".into(),
            total,
            done,
            rate_from: (done > 0).then_some((started, first)),
            message: message.into(),
        };
        state.line(started + Duration::from_secs(elapsed))
    }

    #[test]
    fn a_log_line_says_how_far_how_long_and_how_much_is_left() {
        let line = at(12, 48, 0, 252, "loss 1.23");
        assert_eq!(
            line,
            "[progress] 12/48 shards (25 %), 4m12s elapsed, eta 12m36s: loss 1.23"
        );
    }

    #[test]
    fn no_eta_before_the_first_unit_or_after_the_last() {
        assert_eq!(
            at(0, 63, 0, 9, ""),
            "[progress] 0/63 shards (0 %), 9s elapsed"
        );
        assert_eq!(
            at(63, 63, 0, 3 * 3600 + 125, ""),
            "[progress] 63/63 shards (100 %), 3h02m elapsed"
        );
    }

    #[test]
    fn the_eta_of_a_resumed_run_counts_only_the_work_done_now() {
        // 500 steps resumed at once, then 37 more in 30 s: 963 left at 0.81 s each.
        assert_eq!(
            at(537, 1500, 500, 30, ""),
            "[progress] 537/1500 shards (36 %), 30s elapsed, eta 13m00s"
        );
    }
}
