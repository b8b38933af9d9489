//! `gerel piglit`: piglit's OpenGL 1.0–1.5 tests and those of the extensions
//! that became core in GL 1.3/1.4 (multisample, cube map, point parameters,
//! env combine/crossbar, fog coord, generate mipmap, LOD bias, depth texture),
//! taken from the `quick_gl` profile and run the way `piglit run -p glx`
//! runs them, but each in window mode (`-auto`, no `-fbo`), under GLX on gerel
//! through the drop-in directory — and, with `--reference`, on Mesa's
//! llvmpipe and on llvmpipe reporting gerel's GL version, in the same run.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The test groups of the subset (name prefixes in the profile).
const SUBSET: &[&str] = &[
    "spec@!opengl 1.0@",
    "spec@!opengl 1.1@",
    "spec@!opengl 1.2@",
    "spec@!opengl 1.3@",
    "spec@!opengl 1.4@",
    "spec@!opengl 1.5@",
    "spec@arb_multisample@",
    "spec@arb_texture_cube_map@",
    "spec@arb_point_parameters@",
    "spec@arb_point_sprite@",
    "spec@ext_texture_env_combine@",
    "spec@arb_texture_env_crossbar@",
    "spec@ext_fog_coord@",
    "spec@arb_occlusion_query@",
    "spec@sgis_generate_mipmap@",
    "spec@ext_texture_lod_bias@",
    "spec@arb_depth_texture@",
];

/// How long a test may run before it counts as hung. `streaming-texture-leak`
/// (5000 texture uploads and draws) takes 59–60 s on gerel on this 2-core VM
/// (48 s of it kernel time: page faults of the uploads) and passes, and
/// took the same with the code of before the fragment pipeline; at a limit of
/// 60 s it was recorded as a pass on one day and a timeout on the next. The
/// limit detects hangs; it is not a tolerance on results.
const TIMEOUT: Duration = Duration::from_secs(120);

/// One test of the profile: its name and command line.
#[derive(Clone, Debug)]
struct Test {
    name: String,
    command: Vec<String>,
}

/// What runs the tests.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Renderer {
    Gerel,
    Llvmpipe,
    LlvmpipeAtOurVersion,
}

impl Renderer {
    fn label(self) -> String {
        let version = gerel::context::GL_VERSION_NUMBER;
        match self {
            Renderer::Gerel => format!("gerel (GL {version})"),
            Renderer::Llvmpipe => "Mesa llvmpipe".into(),
            Renderer::LlvmpipeAtOurVersion => format!("llvmpipe reporting GL {version}"),
        }
    }
}

/// One test's outcome: piglit's result word and the line that says why.
#[derive(Clone, Debug)]
struct Outcome {
    result: String,
    why: String,
}

struct Options {
    reference: bool,
    jobs: usize,
    only: Vec<String>,
    out: Option<PathBuf>,
}

fn parse(args: &[String]) -> Result<Options, String> {
    let mut o = Options { reference: false, jobs: 2, only: Vec::new(), out: None };
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "--reference" => o.reference = true,
            "--jobs" => {
                let n = args.get(i + 1).ok_or("--jobs needs a number")?;
                o.jobs = n.parse::<usize>().map_err(|_| format!("--jobs: {n}"))?.max(1);
                i += 1;
            }
            "--out" => {
                o.out = Some(PathBuf::from(args.get(i + 1).ok_or("--out needs a file")?));
                i += 1;
            }
            "--only" => {
                o.only = args[i + 1..].to_vec();
                break;
            }
            a => return Err(format!("unexpected argument {a}")),
        }
        i += 1;
    }
    Ok(o)
}

fn piglit_dir() -> PathBuf {
    std::env::var_os("GEREL_PIGLIT_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("/usr/lib/x86_64-linux-gnu/piglit"))
}

/// XML attribute text with its five escapes undone.
fn unescape(s: &str) -> String {
    s.replace("&lt;", "<").replace("&gt;", ">").replace("&quot;", "\"").replace("&apos;", "'").replace("&amp;", "&")
}

/// The strings of a Python list literal such as `['bin', '-arg']`.
fn python_strings(list: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut chars = list.chars();
    while let Some(c) = chars.next() {
        if c == '\'' || c == '"' {
            let mut item = String::new();
            while let Some(d) = chars.next() {
                match d {
                    '\\' => item.extend(chars.next()),
                    d if d == c => break,
                    d => item.push(d),
                }
            }
            out.push(item);
        }
    }
    out
}

/// The subset's tests from `quick_gl.xml.gz`, in profile order.
fn subset(dir: &Path) -> Result<Vec<Test>, String> {
    let profile = dir.join("tests/quick_gl.xml.gz");
    let out = Command::new("zcat").arg(&profile).output().map_err(|e| format!("zcat: {e}"))?;
    if !out.status.success() {
        return Err(format!("cannot read {} (apt-get install -y piglit)", profile.display()));
    }
    let text = String::from_utf8_lossy(&out.stdout);
    let mut tests = Vec::new();
    for chunk in text.split("<Test ").skip(1) {
        let attr = |key: &str| {
            let start = chunk.find(key)? + key.len();
            let end = chunk[start..].find('"')? + start;
            Some(unescape(&chunk[start..end]))
        };
        let (Some(name), Some(command)) = (attr(" name=\""), attr("name=\"command\" value=\"")) else {
            continue;
        };
        if SUBSET.iter().any(|p| name.starts_with(p)) {
            tests.push(Test { name, command: python_strings(&command) });
        }
    }
    Ok(tests)
}

/// The GL feature a missing entry point belongs to.
fn feature_of(function: &str) -> &'static str {
    let any = |prefixes: &[&str]| prefixes.iter().any(|p| function.starts_with(p));
    if any(&["glGenQueries", "glBeginQuery", "glEndQuery", "glGetQuery", "glIsQuery", "glDeleteQueries"]) {
        "occlusion queries (GL 1.5), not yet"
    } else {
        "a GL entry point gerel lacks"
    }
}

/// Tests that loop forever on gerel, and why (found by reading their source).
/// None at present: `max-texture-size` looped while gerel lacked
/// GL_ARB_texture_rectangle (it reads GL_MAX_RECTANGLE_TEXTURE_SIZE unasked).
const KNOWN_HANGS: &[(&str, &str)] = &[];

/// Tests gerel fails, and why (found by reading their source and output).
const KNOWN_FAILURES: &[(&str, &str)] = &[
    (
        "@gl-1.0-beginend-coverage",
        "GL names GL_INVALID_ENUM for glMaterialf, glLightModelf, glTexGenf and glTexParameterf given a \
         vector parameter, which gerel raises and Mesa (whose behaviour the test expects) does not",
    ),
    ("@windowoverlap", "the test's binary is not in Debian's piglit package (it cannot start on Mesa either)"),
    (
        "@teximage-scale-bias",
        "it asks for no alpha bits and expects alpha 0.5 back; in a buffer without alpha, alpha reads 1 \
         (llvmpipe fails it the same way)",
    ),
];

/// Tests gerel skips without saying why, and the reason (from their source).
/// None at present: `gl-1.4-rgba-mipmap-texture-with-rgb-visual` skipped
/// while every GLX configuration of gerel's had alpha bits.
const KNOWN_SKIPS: &[(&str, &str)] = &[];

/// Why a test did not pass, from what it printed (and whether it asked for a
/// multisample visual).
fn explain(output: &str, multisample: bool) -> String {
    if let Some(at) = output.find("GetProcAddress failed for \"") {
        let rest = &output[at + 27..];
        let f = &rest[..rest.find('"').unwrap_or(rest.len())];
        return format!("needs `{f}`: {}", feature_of(f));
    }
    let lines: Vec<&str> = output.lines().map(str::trim).filter(|l| !l.is_empty()).collect();
    for l in &lines {
        if let Some(v) = l.strip_prefix("Test requires GL version ") {
            return format!("needs GL {v} (gerel reports {})", gerel::context::GL_VERSION_NUMBER);
        }
        if let Some(e) = l.strip_prefix("Test requires ") {
            return format!("needs {e}, which gerel does not offer yet");
        }
        if let Some(at) = l.find("Requested a OpenGL ") {
            let v = l[at + 19..].split_whitespace().next().unwrap_or("?");
            return format!("needs a GL {v} context (gerel reports {})", gerel::context::GL_VERSION_NUMBER);
        }
        if l.contains("waffle_config_choose failed") {
            return if multisample {
                "needs more samples than gerel's multisample configurations have (4)".into()
            } else {
                "no GLX configuration has what it asks for".into()
            };
        }
    }
    lines
        .iter()
        .rev()
        .find(|l| !l.starts_with("PIGLIT: {\"result\"") && !l.starts_with("PIGLIT: {\"subtest\""))
        .map(|l| l.chars().take(120).collect())
        .unwrap_or_default()
}

/// Run one test once.
fn run_once(dir: &Path, test: &Test, renderer: Renderer, display: &str, dropin: &Path) -> Outcome {
    let Some((bin, args)) = test.command.split_first() else {
        return Outcome { result: "fail".into(), why: "empty command".into() };
    };
    let mut cmd = Command::new(dir.join("bin").join(bin));
    cmd.args(args.iter().filter(|a| *a != "-fbo" && *a != "-auto"))
        .arg("-auto")
        .current_dir(dir)
        .env("DISPLAY", display)
        .env("PIGLIT_PLATFORM", "glx")
        .env("PIGLIT_SOURCE_DIR", dir)
        .env_remove("LD_LIBRARY_PATH")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    match renderer {
        Renderer::Gerel => {
            cmd.env("LD_LIBRARY_PATH", dropin);
        }
        Renderer::Llvmpipe => {
            cmd.env("GALLIUM_DRIVER", "llvmpipe");
        }
        Renderer::LlvmpipeAtOurVersion => {
            cmd.env("GALLIUM_DRIVER", "llvmpipe").env("MESA_GL_VERSION_OVERRIDE", gerel::context::GL_VERSION_NUMBER);
        }
    }
    let Ok(mut child) = cmd.spawn() else {
        return Outcome { result: "fail".into(), why: format!("cannot start {bin}") };
    };
    // Read both pipes on threads so a chatty test cannot block on a full pipe.
    let pipe = |p: Option<Box<dyn std::io::Read + Send>>| {
        std::thread::spawn(move || {
            let mut s = String::new();
            if let Some(mut p) = p {
                let _ = p.read_to_string(&mut s);
            }
            s
        })
    };
    let out = pipe(child.stdout.take().map(|p| Box::new(p) as Box<dyn std::io::Read + Send>));
    let err = pipe(child.stderr.take().map(|p| Box::new(p) as Box<dyn std::io::Read + Send>));
    let start = Instant::now();
    let status = loop {
        match child.try_wait() {
            Ok(Some(s)) => break Some(s),
            Ok(None) if start.elapsed() > TIMEOUT => {
                let _ = child.kill();
                let _ = child.wait();
                break None;
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(5)),
            Err(_) => break None,
        }
    };
    let output = out.join().unwrap_or_default() + &err.join().unwrap_or_default();
    let multisample = args.iter().any(|a| a.starts_with("-samples="));
    let explain = |output: &str| explain(output, multisample);
    let Some(status) = status else {
        let why = match KNOWN_HANGS.iter().find(|(name, _)| test.name.ends_with(name)) {
            Some((_, why)) => format!("no result in {} s: {why}", TIMEOUT.as_secs()),
            None => format!("no result in {} s", TIMEOUT.as_secs()),
        };
        return Outcome { result: "timeout".into(), why };
    };
    if let Some(sig) = std::os::unix::process::ExitStatusExt::signal(&status) {
        return Outcome { result: "crash".into(), why: format!("killed by signal {sig}: {}", explain(&output)) };
    }
    let key = "PIGLIT: {\"result\": \"";
    let result = output.rfind(key).map(|at| {
        let rest = &output[at + key.len()..];
        rest[..rest.find('"').unwrap_or(0)].to_string()
    });
    match result {
        Some(r) => {
            let known = KNOWN_FAILURES.iter().find(|(name, _)| test.name.ends_with(name));
            let why = match known {
                _ if r == "pass" => String::new(),
                Some((_, why)) if renderer == Renderer::Gerel && r == "fail" => why.to_string(),
                _ if renderer == Renderer::Gerel && r == "skip" => {
                    match KNOWN_SKIPS.iter().find(|(name, _)| test.name.ends_with(name)) {
                        Some((_, why)) => why.to_string(),
                        None => explain(&output),
                    }
                }
                _ => explain(&output),
            };
            Outcome { result: r, why }
        }
        None => Outcome { result: "fail".into(), why: format!("no result line: {}", explain(&output)) },
    }
}

/// Run one test; retried when the X server refused the connection (Xvfb does
/// that under a burst of connects, with or without gerel: a 3-line Xlib
/// program started 400 times, 8 at a time, fails ~2%).
fn run_test(dir: &Path, test: &Test, renderer: Renderer, display: &str, dropin: &Path) -> Outcome {
    let mut outcome = run_once(dir, test, renderer, display, dropin);
    for _ in 0..5 {
        if !outcome.why.contains("XOpenDisplay failed") {
            break;
        }
        std::thread::sleep(Duration::from_millis(100));
        outcome = run_once(dir, test, renderer, display, dropin);
    }
    outcome
}

/// Run `tests` on `renderer`, `jobs` at a time, in order.
fn run_all(dir: &Path, tests: &[Test], renderer: Renderer, jobs: usize, display: &str, dropin: &Path) -> Vec<Outcome> {
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results = std::sync::Mutex::new(vec![None; tests.len()]);
    std::thread::scope(|s| {
        for _ in 0..jobs {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let Some(t) = tests.get(i) else { break };
                    let o = run_test(dir, t, renderer, display, dropin);
                    results.lock().unwrap_or_else(|e| e.into_inner())[i] = Some(o);
                }
            });
        }
    });
    results
        .into_inner()
        .unwrap_or_else(|e| e.into_inner())
        .into_iter()
        .map(|o| o.unwrap_or(Outcome { result: "fail".into(), why: "not run".into() }))
        .collect()
}

/// An Xvfb of our own, so results do not depend on the user's screen.
struct Xvfb(std::process::Child, String);

impl Xvfb {
    fn start() -> Result<Xvfb, String> {
        use std::io::BufRead;
        let mut child = Command::new("Xvfb")
            .args(["-displayfd", "1", "-screen", "0", "1024x768x24", "-nolisten", "tcp"])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .map_err(|e| format!("Xvfb: {e} (apt-get install -y xvfb)"))?;
        let mut number = String::new();
        let stdout = child.stdout.take().ok_or("Xvfb: no stdout")?;
        std::io::BufReader::new(stdout).read_line(&mut number).map_err(|e| e.to_string())?;
        Ok(Xvfb(child, format!(":{}", number.trim())))
    }
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

const RESULTS: &[&str] = &["pass", "fail", "skip", "crash", "timeout", "warn"];

fn counts(outcomes: &[Outcome]) -> Vec<usize> {
    RESULTS.iter().map(|r| outcomes.iter().filter(|o| o.result == *r).count()).collect()
}

/// The Markdown report: totals, then one row per test.
fn report(tests: &[Test], runs: &[(Renderer, Vec<Outcome>)]) -> String {
    let mut md = String::from(
        "# piglit on gerel: OpenGL 1.0–1.5 and the extensions of GL 1.3/1.4\n\n\
         Generated by `cargo run --release -- piglit --reference --out docs/piglit.md` (see README): piglit's \
         `quick_gl` tests named `spec@!opengl 1.[0-5]@…` and those of `arb_multisample`, `arb_texture_cube_map`, \
         `arb_point_parameters`, `arb_point_sprite`, `ext_texture_env_combine`, `arb_texture_env_crossbar`, \
         `ext_fog_coord`, `arb_occlusion_query`, `sgis_generate_mipmap`, `ext_texture_lod_bias` and \
         `arb_depth_texture`, each run with `-auto` (window \
         mode) under GLX on an Xvfb, on gerel through the drop-in directory and on Mesa 22.3.6 in the same run.\n\n",
    );
    md += &format!("| renderer | {} |\n|---|{}\n", RESULTS.join(" | "), "---|".repeat(RESULTS.len()));
    for (r, o) in runs {
        let c = counts(o);
        md += &format!("| {} | {} |\n", r.label(), c.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(" | "));
    }
    md += "\nWhy gerel does not pass a test is said next to it: the missing feature a test needs first, the GL \
           version or extension it requires, or what it printed.\n\n";
    md += &format!(
        "| test | {} | why (gerel) |\n|---|{}---|\n",
        runs.iter().map(|(r, _)| r.label()).collect::<Vec<_>>().join(" | "),
        "---|".repeat(runs.len())
    );
    for (i, t) in tests.iter().enumerate() {
        let cells: Vec<&str> = runs.iter().map(|(_, o)| o[i].result.as_str()).collect();
        let why = runs.first().map_or("", |(_, o)| o[i].why.as_str()).replace('|', "\\|");
        md += &format!("| `{}` | {} | {} |\n", t.name, cells.join(" | "), why);
    }
    md
}

/// `gerel piglit [--reference] [--jobs N] [--out FILE] [--only NAME...]`.
pub fn main(args: &[String], dropin: &Path) -> Result<std::process::ExitCode, String> {
    let o = parse(args)?;
    let dir = piglit_dir();
    let mut tests = subset(&dir)?;
    if !o.only.is_empty() {
        tests.retain(|t| o.only.contains(&t.name));
        if tests.len() != o.only.len() {
            return Err("--only names a test outside the subset".into());
        }
    }
    let xvfb = Xvfb::start()?;
    let mut renderers = vec![Renderer::Gerel];
    if o.reference {
        renderers.extend([Renderer::Llvmpipe, Renderer::LlvmpipeAtOurVersion]);
    }
    let mut runs = Vec::new();
    for r in renderers {
        let start = Instant::now();
        let outcomes = run_all(&dir, &tests, r, o.jobs, &xvfb.1, dropin);
        let c = counts(&outcomes);
        eprintln!(
            "{:<28} {} tests in {:.0} s: {}",
            r.label(),
            tests.len(),
            start.elapsed().as_secs_f64(),
            RESULTS.iter().zip(&c).map(|(n, k)| format!("{n} {k}")).collect::<Vec<_>>().join(", ")
        );
        runs.push((r, outcomes));
    }
    let md = report(&tests, &runs);
    match &o.out {
        Some(path) => std::fs::write(path, &md).map_err(|e| format!("{}: {e}", path.display()))?,
        None => print!("{md}"),
    }
    // With --only, the exit status says whether every named test passed on gerel.
    let all_pass = runs[0].1.iter().all(|x| x.result == "pass");
    Ok(if o.only.is_empty() || all_pass { std::process::ExitCode::SUCCESS } else { std::process::ExitCode::FAILURE })
}
