//! The long fuzzing run (`make fuzz SECONDS=600`): the generators and checks of
//! `tests/support/fuzz_gen.rs` (the seeded test `tests/model/fuzz.rs` runs
//! them a fixed number of times in `make test`) with fresh seeds until the
//! time is up.
//!
//! ```text
//! cargo run --profile opt-test --example fuzz -- [--seconds 300] [--budget 2]
//!     [--seed N] [--out target/fuzz] [--only humanoid,tree,state,options] [--known]
//! ```
//!
//! Each case runs under `catch_unwind`; a failure (a panic or a violated
//! property) is shrunk and written to `<out>/<generator>-<n>.xml|json`, a case
//! slower than `--budget` seconds to `<out>/<generator>-slow-<n>.…`, each with
//! a line on stdout. A case still running after ten budgets (at least 20 s) is
//! a hang: it is written to `<out>/<generator>-hang.…` and the run stops. The
//! exit status is 1 if anything was written. Cases of the known bug
//! (`fuzz_gen::BUG_REDUNDANT_JOINTS`) are counted, not written (with
//! `--known`: failures like the others).

#[path = "../tests/support/alloc.rs"]
#[allow(dead_code)]
mod alloc;
#[path = "../tests/support/fuzz_gen.rs"]
mod fuzz_gen;

use fuzz_gen::*;
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::TestRunner;
use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

struct Args {
    seconds: f64,
    budget: f64,
    seed: u64,
    out: PathBuf,
    only: Option<Vec<String>>,
    /// Treat cases of the known bug as failures (shrink and write them).
    known: bool,
}

fn parse_args() -> Args {
    let now = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_nanos() as u64).unwrap_or(1);
    let mut a = Args { seconds: 300.0, budget: 2.0, seed: now, out: PathBuf::from("target/fuzz"), only: None, known: false };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = || it.next().unwrap_or_else(|| usage(&format!("{flag} needs a value")));
        match flag.as_str() {
            "--seconds" => a.seconds = value().parse().unwrap_or_else(|_| usage("--seconds: a number")),
            "--budget" => a.budget = value().parse().unwrap_or_else(|_| usage("--budget: a number")),
            "--seed" => a.seed = value().parse().unwrap_or_else(|_| usage("--seed: an integer")),
            "--out" => a.out = PathBuf::from(value()),
            "--only" => a.only = Some(value().split(',').map(String::from).collect()),
            "--known" => a.known = true,
            "-h" | "--help" => usage(""),
            other => usage(&format!("unknown argument {other}")),
        }
    }
    if !(a.seconds >= 0.0 && a.budget > 0.0) {
        usage("--seconds must be ≥ 0 and --budget > 0");
    }
    a
}

fn usage(message: &str) -> ! {
    eprintln!("{message}\nusage: fuzz [--seconds S] [--budget S] [--seed N] [--out DIR] [--only humanoid,tree,state,options] [--known]");
    std::process::exit(2)
}

thread_local! {
    /// The message and location of the last panic on this thread (the hook is quiet).
    static LAST_PANIC: RefCell<String> = const { RefCell::new(String::new()) };
}

/// The case being run, for the watchdog: generator, extension, text, start.
type Current = Arc<Mutex<Option<(String, &'static str, String, Instant)>>>;

#[derive(Default)]
struct Stats {
    cases: u64,
    seconds: f64,
    accepted: u64,
    rejected: u64,
    known: u64,
    failures: u64,
    slow: u64,
}

struct Generator<'a> {
    name: &'static str,
    ext: &'static str,
    /// Runs cases for about `slice`; returns nothing, updates `stats`.
    run: Box<dyn FnMut(Duration, &mut Stats, &Ctx) + 'a>,
}

struct Ctx {
    out: PathBuf,
    known: bool,
    budget: f64,
    current: Current,
}

/// Runs a check under catch_unwind, with the panic's location from the hook.
fn caught<T: ?Sized>(check: &(impl Fn(&T) -> Result<Verdict, String> + ?Sized), value: &T) -> Result<Verdict, String> {
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| check(value)));
    match r {
        Ok(r) => r,
        Err(_) => Err(format!("panic: {}", LAST_PANIC.with(|p| p.borrow().clone()))),
    }
}

fn write_case(ctx: &Ctx, name: &str, kind: &str, ext: &str, text: &str) -> PathBuf {
    let _ = std::fs::create_dir_all(&ctx.out);
    let mut n = 0;
    loop {
        let path = ctx.out.join(format!("{name}{kind}-{n}.{ext}"));
        if !path.exists() {
            if let Err(e) = std::fs::write(&path, text) {
                eprintln!("cannot write {}: {e}", path.display());
            }
            return path;
        }
        n += 1;
    }
}

fn generator<'a, S>(
    name: &'static str,
    ext: &'static str,
    strategy: S,
    mut runner: TestRunner,
    render: impl Fn(&S::Value) -> String + 'a,
    check: impl Fn(&S::Value) -> Result<Verdict, String> + 'a,
) -> Generator<'a>
where
    S: Strategy + 'a,
{
    let run = move |slice: Duration, stats: &mut Stats, ctx: &Ctx| {
        let until = Instant::now() + slice;
        while Instant::now() < until {
            let Ok(mut tree) = strategy.new_tree(&mut runner) else { continue };
            let value = tree.current();
            let text = render(&value);
            *ctx.current.lock().unwrap() = Some((name.to_string(), ext, text.clone(), Instant::now()));
            let started = Instant::now();
            let strict = |v: &S::Value| match check(v) {
                Ok(Verdict::KnownBug(what)) if ctx.known => Err(format!("known bug: {what}")),
                other => other,
            };
            let result = caught(&strict, &value);
            let seconds = started.elapsed().as_secs_f64();
            *ctx.current.lock().unwrap() = None;
            stats.cases += 1;
            stats.seconds += seconds;
            match result {
                Ok(Verdict::Accepted) => stats.accepted += 1,
                Ok(Verdict::Rejected) => stats.rejected += 1,
                Ok(Verdict::KnownBug(_)) => stats.known += 1,
                Err(message) => {
                    stats.failures += 1;
                    // Shrink (proptest's simplify/complicate), for at most 30 s.
                    let (mut smallest, mut why) = (text.clone(), message.clone());
                    let shrink_until = Instant::now() + Duration::from_secs(30);
                    if tree.simplify() {
                        while Instant::now() < shrink_until {
                            match caught(&strict, &tree.current()) {
                                Err(m) => {
                                    smallest = render(&tree.current());
                                    why = m;
                                    if !tree.simplify() {
                                        break;
                                    }
                                }
                                Ok(_) => {
                                    if !tree.complicate() {
                                        break;
                                    }
                                }
                            }
                        }
                    }
                    let path = write_case(ctx, name, "", ext, &smallest);
                    if smallest.len() != text.len() {
                        write_case(ctx, name, "-unshrunk", ext, &text);
                    }
                    println!("FAIL {name}: {} -> {}", clip(&why), path.display());
                }
            }
            if seconds > ctx.budget {
                stats.slow += 1;
                let path = write_case(ctx, name, "-slow", ext, &text);
                println!("SLOW {name}: {seconds:.2} s > {} s -> {}", ctx.budget, path.display());
            }
        }
    };
    Generator { name, ext, run: Box::new(run) }
}

fn clip(s: &str) -> String {
    let line = s.replace('\n', " ");
    if line.chars().count() > 300 {
        line.chars().take(300).collect::<String>() + "…"
    } else {
        line
    }
}

fn main() {
    let args = parse_args();
    std::panic::set_hook(Box::new(|info| {
        let text = info.to_string();
        let _ = LAST_PANIC.try_with(|p| *p.borrow_mut() = text);
    }));
    let current: Current = Arc::new(Mutex::new(None));
    let ctx = Ctx { out: args.out.clone(), known: args.known, budget: args.budget, current: current.clone() };

    // The watchdog: a case running far past its budget is a hang.
    let hang_after = (10.0 * args.budget).max(20.0);
    {
        let (current, out) = (current.clone(), args.out.clone());
        std::thread::spawn(move || loop {
            std::thread::sleep(Duration::from_millis(250));
            if let Some((name, ext, text, started)) = current.lock().unwrap().clone() {
                if started.elapsed().as_secs_f64() > hang_after {
                    let _ = std::fs::create_dir_all(&out);
                    let path = out.join(format!("{name}-hang.{ext}"));
                    let _ = std::fs::write(&path, &text);
                    println!("HANG {name}: a case ran more than {hang_after} s -> {}", path.display());
                    std::process::exit(1);
                }
            }
        });
    }

    println!(
        "fuzz: {} s, seed {}, per-case budget {} s, reproducers in {}",
        args.seconds,
        args.seed,
        args.budget,
        Path::new(&args.out).display()
    );
    let seed = |k: u64| args.seed.wrapping_mul(0x9e37_79b9_7f4a_7c15).wrapping_add(k);
    let mut generators = vec![
        generator("humanoid", "xml", humanoid_mutation(), seeded_runner(1, seed(1)), |x: &String| x.clone(), |x: &String| check_mjcf(x)),
        generator("tree", "xml", random_tree(), seeded_runner(1, seed(2)), |x: &String| x.clone(), |x: &String| check_mjcf(x)),
        generator("state", "json", state_case(), seeded_runner(1, seed(3)), |c: &StateCase| c.render(), |c: &StateCase| {
            check_state(state_model(c.model), &c.render())
        }),
        generator("options", "json", options_case(), seeded_runner(1, seed(4)), |c: &OptionsCase| c.render(), check_options),
    ];
    if let Some(only) = &args.only {
        generators.retain(|g| only.iter().any(|o| o == g.name));
        if generators.is_empty() {
            usage("--only: none of humanoid, tree, state, options");
        }
    }
    let mut stats: Vec<Stats> = generators.iter().map(|_| Stats::default()).collect();
    let started = Instant::now();
    let total = Duration::from_secs_f64(args.seconds);
    let slice = Duration::from_millis(500);
    let mut last_report = Instant::now();
    'outer: loop {
        for (g, s) in generators.iter_mut().zip(&mut stats) {
            let left = total.saturating_sub(started.elapsed());
            if left.is_zero() {
                break 'outer;
            }
            (g.run)(slice.min(left), s, &ctx);
        }
        if last_report.elapsed() > Duration::from_secs(30) {
            last_report = Instant::now();
            let line: Vec<String> = generators.iter().zip(&stats).map(|(g, s)| format!("{} {}", g.name, s.cases)).collect();
            println!("  {:.0} s: {}", started.elapsed().as_secs_f64(), line.join(", "));
        }
    }
    let wall = started.elapsed().as_secs_f64();
    let mut bad = 0;
    println!("fuzz: {wall:.0} s");
    for (g, s) in generators.iter().zip(&stats) {
        let share = wall / generators.len() as f64;
        println!(
            "  {:<8} {:>9} cases, {:>7.0} cases/s ({:.2} ms per case): {} accepted, {} rejected, {} known bug; {} failures, {} slow ({})",
            g.name,
            s.cases,
            s.cases as f64 / share.max(1e-9),
            1e3 * s.seconds / (s.cases.max(1) as f64),
            s.accepted,
            s.rejected,
            s.known,
            s.failures,
            s.slow,
            g.ext,
        );
        bad += s.failures + s.slow;
    }
    if bad > 0 {
        println!("fuzz: {bad} reproducer(s) written to {}", args.out.display());
        std::process::exit(1);
    }
    println!("fuzz: no failure");
}
