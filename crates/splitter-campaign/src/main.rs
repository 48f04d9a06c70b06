//! `splitter-campaign`: random cases through the engine on every core,
//! until a number of strikes, checking every invariant after every action.
//!
//! ```text
//! cargo run --release -p splitter-campaign -- --strikes 1000000 [--threads 2] [--seed 1] [--out failures.txt]
//! ```
//!
//! `--replay FILE` replays the cases in FILE instead, and `--case N` runs
//! case N alone and prints it.
//!
//! Failing cases are minimised and written in the case format of
//! `tests/data/failing-cases.txt` (to stderr, and appended to `--out`).
//! Prints a progress line a minute (with the slowest strike and
//! `validate()` so far) and a JSON summary at the end; exits
//! with 1 when anything failed.

use splitter_campaign::{minimise, run, Action, Case, Run};
use std::fmt::Write as _;
use std::io::Write as _;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// The campaign's settings.
struct Settings {
    strikes: u64,
    threads: usize,
    seed: u64,
    out: Option<String>,
    /// Run only this case and print it.
    case: Option<u64>,
    /// Replay the cases in this file instead.
    replay: Option<String>,
}

fn settings() -> Result<Settings, String> {
    let mut s = Settings {
        strikes: 1_000_000,
        threads: std::thread::available_parallelism().map_or(1, |n| n.get()),
        seed: 1,
        out: None,
        case: None,
        replay: None,
    };
    let mut args = std::env::args().skip(1);
    while let Some(flag) = args.next() {
        let mut value = || args.next().ok_or(format!("{flag} needs a value"));
        let number = |v: String| v.parse::<u64>().map_err(|e| format!("{flag} {v}: {e}"));
        match flag.as_str() {
            "--strikes" => s.strikes = number(value()?)?,
            "--threads" => s.threads = number(value()?)?.max(1) as usize,
            "--seed" => s.seed = number(value()?)?,
            "--out" => s.out = Some(value()?),
            "--case" => s.case = Some(number(value()?)?),
            "--replay" => s.replay = Some(value()?),
            "--help" | "-h" => {
                return Err("usage: splitter-campaign [--strikes N (1000000)] [--threads N (all cores)] [--seed N (1)] [--out FILE] [--case INDEX] [--replay FILE]".into())
            }
            other => return Err(format!("unknown argument '{other}' (see --help)")),
        }
    }
    Ok(s)
}

/// Totals over every case run so far.
#[derive(Default)]
struct Totals {
    cases: u64,
    strikes: u64,
    /// Strikes per glass kind, in `Glass::ALL` order.
    by_glass: [u64; 3],
    /// Seconds spent per glass kind (rows) in actions, validation and
    /// shard checks (columns).
    spent: [[f64; 3]; 3],
    failures: Vec<Case>,
    slowest_strike: Option<(Duration, Case)>,
    slowest_validate: Option<(Duration, Case)>,
}

impl Totals {
    fn add(&mut self, r: &Run) {
        self.cases += 1;
        self.strikes += r.strikes;
        let glass = splitter::Glass::ALL
            .iter()
            .position(|g| *g == r.case.pane.glass);
        self.by_glass[glass.unwrap_or(0)] += r.strikes;
        for (total, d) in self.spent[glass.unwrap_or(0)].iter_mut().zip(r.spent) {
            *total += d.as_secs_f64();
        }
        let upto = |i: usize| {
            let mut c = r.case.clone();
            c.actions.truncate(i + 1);
            c
        };
        if self
            .slowest_strike
            .as_ref()
            .is_none_or(|(d, _)| r.slowest_strike.0 > *d)
        {
            self.slowest_strike = Some((r.slowest_strike.0, upto(r.slowest_strike.1)));
        }
        if self
            .slowest_validate
            .as_ref()
            .is_none_or(|(d, _)| r.slowest_validate.0 > *d)
        {
            self.slowest_validate = Some((r.slowest_validate.0, upto(r.slowest_validate.1)));
        }
    }
}

fn main() -> ExitCode {
    let settings = match settings() {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(2);
        }
    };
    if let Some(path) = &settings.replay {
        return replay_file(path);
    }
    if let Some(index) = settings.case {
        let started = Instant::now();
        let r = run(settings.seed, index);
        print!("{}", r.case);
        println!(
            "# {:.1} ms, slowest strike {:.1} ms (action {}), slowest validate {:.1} ms (action {}), failure: {:?}",
            started.elapsed().as_secs_f64() * 1e3,
            r.slowest_strike.0.as_secs_f64() * 1e3,
            r.slowest_strike.1,
            r.slowest_validate.0.as_secs_f64() * 1e3,
            r.slowest_validate.1,
            r.failure
        );
        return ExitCode::SUCCESS;
    }
    let started = Instant::now();
    let next = AtomicU64::new(0);
    let done = AtomicBool::new(false);
    let totals = Mutex::new(Totals::default());
    let out = Mutex::new(());
    std::thread::scope(|scope| {
        let workers: Vec<_> = (0..settings.threads)
            .map(|_| {
                scope.spawn(|| loop {
                    if totals.lock().expect("no panics").strikes >= settings.strikes {
                        break;
                    }
                    let index = next.fetch_add(1, Ordering::Relaxed);
                    let r = run(settings.seed, index);
                    if let Some(failure) = &r.failure {
                        let mut case = minimise(&r.case, failure);
                        case.title = format!("{}: {}", r.case.title, failure.what);
                        record(&settings, &out, &case);
                        totals.lock().expect("no panics").failures.push(case);
                    }
                    totals.lock().expect("no panics").add(&r);
                })
            })
            .collect();
        scope.spawn(|| {
            let mut last = Instant::now();
            while !done.load(Ordering::Relaxed) {
                std::thread::sleep(Duration::from_millis(200));
                if last.elapsed() >= Duration::from_secs(60) {
                    last = Instant::now();
                    let t = totals.lock().expect("no panics");
                    let ms = |s: &Option<(Duration, Case)>| {
                        s.as_ref().map_or(0.0, |(d, _)| d.as_secs_f64() * 1e3)
                    };
                    eprintln!(
                        "{:.1} min: {} strikes in {} cases, {} failures; slowest strike {:.1} ms, validate {:.1} ms",
                        started.elapsed().as_secs_f64() / 60.0,
                        t.strikes,
                        t.cases,
                        t.failures.len(),
                        ms(&t.slowest_strike),
                        ms(&t.slowest_validate)
                    );
                }
            }
        });
        for w in workers {
            w.join().expect("a worker panicked");
        }
        done.store(true, Ordering::Relaxed);
    });
    let t = totals.into_inner().expect("no panics");
    println!("{}", summary(&settings, &t, started.elapsed()));
    if t.failures.is_empty() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

/// Replays every case in the file at `path`; prints each failure.
fn replay_file(path: &str) -> ExitCode {
    let cases = match std::fs::read_to_string(path)
        .map_err(|e| e.to_string())
        .and_then(|t| splitter_campaign::parse(&t))
    {
        Ok(c) => c,
        Err(e) => {
            eprintln!("{path}: {e}");
            return ExitCode::from(2);
        }
    };
    let mut failed = 0;
    for case in &cases {
        if let Err(f) = splitter_campaign::replay(case) {
            failed += 1;
            println!("{}: after action {:?}: {}", case.title, f.after, f.what);
        }
    }
    println!("{failed} of {} cases fail", cases.len());
    ExitCode::from(u8::from(failed > 0))
}

/// Prints a failing case to stderr and appends it to `--out`.
fn record(settings: &Settings, lock: &Mutex<()>, case: &Case) {
    let _guard = lock.lock().expect("no panics");
    eprintln!("FAILED\n{case}");
    if let Some(path) = &settings.out {
        let file = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(path);
        if let Err(e) = file.and_then(|mut f| writeln!(f, "{case}")) {
            eprintln!("could not append to {path}: {e}");
        }
    }
}

/// The JSON summary line.
fn summary(settings: &Settings, t: &Totals, took: Duration) -> String {
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    let describe = |slowest: &Option<(Duration, Case)>| match slowest {
        Some((d, case)) => {
            let strikes = case
                .actions
                .iter()
                .filter(|a| matches!(a, Action::Strike(_)))
                .count();
            let p = &case.pane;
            format!(
                "{{\"ms\":{:.3},\"case\":\"{}\",\"pane\":\"{} x {} x {} {}\",\"strike\":{strikes}}}",
                ms(*d),
                case.title,
                p.width,
                p.height,
                p.thickness,
                p.glass
            )
        }
        None => "null".into(),
    };
    let mut s = String::new();
    let _ = write!(
        s,
        "{{\"seed\":{},\"threads\":{},\"minutes\":{:.1},\"cases\":{},\"strikes\":{},\"strikes_annealed\":{},\"strikes_tempered\":{},\"strikes_laminated\":{},\"failures\":{},\"seconds_annealed_tempered_laminated\":{:?},\"slowest_strike\":{},\"slowest_validate\":{}}}",
        settings.seed,
        settings.threads,
        took.as_secs_f64() / 60.0,
        t.cases,
        t.strikes,
        t.by_glass[0],
        t.by_glass[1],
        t.by_glass[2],
        t.failures.len(),
        t.spent.map(|row| row.map(|x| (x * 10.0).round() / 10.0)),
        describe(&t.slowest_strike),
        describe(&t.slowest_validate),
    );
    s
}
