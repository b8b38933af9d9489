//! `gerel-bench`: each scene rendered by gerel (with its default threads, and
//! with `GEREL_THREADS=1`) and by Mesa's OSMesa — llvmpipe with its default
//! threads, llvmpipe with `LP_NUM_THREADS=0`, softpipe — in
//! the same run, interleaved frame by frame (A B C D, B C D A, …) after a
//! warm-up, each renderer in its own worker process (Mesa reads its driver
//! choice once per process). Reports per scene and renderer the median frame
//! time with min–max, the ratio to llvmpipe, and the error against llvmpipe's
//! image; writes the table to `target/bench/results.md`, with the lecture's
//! `light.c` start-to-first-frame time and peak memory on gerel and on Mesa.
//!
//! `cargo run --release --bin gerel-bench [-- --frames N] [--warmup N] [--scenes a,b] [--startup RUNS] [--out DIR]`
//!
//! `--window [--scenes light.c,teapot.c,glxgears] [--frames N]`: lecture
//! programs (default `light.c` and `glxgears`) in a real X window instead,
//! gerel against Mesa + freeglut (see `window.rs`).

mod plot;
mod programs;
mod scenes;
mod startup;
mod window;

use gerel::Gl;
use gerel::reference::osmesa::OsMesa;
use std::collections::HashMap;
use std::io::{BufRead, BufReader, Write};
use std::path::PathBuf;
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::time::Instant;

/// A renderer: its name in the table and the environment its worker runs in.
struct Renderer {
    name: &'static str,
    mesa: bool,
    env: &'static [(&'static str, &'static str)],
}

const RENDERERS: &[Renderer] = &[
    Renderer { name: "gerel", mesa: false, env: &[] },
    Renderer { name: "gerel 1 thread", mesa: false, env: &[("GEREL_THREADS", "1")] },
    Renderer { name: "llvmpipe", mesa: true, env: &[("GALLIUM_DRIVER", "llvmpipe")] },
    Renderer { name: "llvmpipe 1 thread", mesa: true, env: &[("GALLIUM_DRIVER", "llvmpipe"), ("LP_NUM_THREADS", "0")] },
    Renderer { name: "softpipe", mesa: true, env: &[("GALLIUM_DRIVER", "softpipe")] },
];

/// The reference renderer's place in [`RENDERERS`].
const LLVMPIPE: usize = 2;

fn out_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target").join("bench")
}

// ---------------------------------------------------------------- worker

/// One renderer's contexts, one per scene (so no scene inherits another's state).
enum Contexts {
    Gerel(HashMap<&'static str, gerel::Context>),
    Mesa(HashMap<&'static str, OsMesa>),
}

impl Contexts {
    /// Run `f` on the scene's context (made and current).
    fn with(&mut self, scene: &scenes::Scene, f: &mut dyn FnMut(&mut dyn Gl)) {
        let (w, h) = scene.size;
        match self {
            Contexts::Gerel(map) => {
                let fresh = !map.contains_key(scene.name);
                let c = map.entry(scene.name).or_insert_with(|| gerel::Context::new(w, h));
                if fresh {
                    (scene.setup)(c);
                }
                f(c)
            }
            Contexts::Mesa(map) => {
                let fresh = !map.contains_key(scene.name);
                let m = map.entry(scene.name).or_insert_with(|| OsMesa::new(w, h).expect("libOSMesa.so.8"));
                m.make_current().expect("OSMesaMakeCurrent");
                if fresh {
                    (scene.setup)(&mut **m);
                }
                f(&mut **m)
            }
        }
    }
}

/// The worker: reads `frame <scene>` (answers the frame's time in ns) and
/// `image <scene> <path>` (writes the scene's RGBA, bottom row first) until EOF.
fn worker(mesa: bool) {
    let scenes = scenes::all();
    let mut contexts = if mesa { Contexts::Mesa(HashMap::new()) } else { Contexts::Gerel(HashMap::new()) };
    let stdout = std::io::stdout();
    for line in std::io::stdin().lock().lines().map_while(Result::ok) {
        let words: Vec<&str> = line.split_whitespace().collect();
        let Some(scene) = words.get(1).and_then(|n| scenes.iter().find(|s| s.name == *n)) else { break };
        let reply = match words[0] {
            "frame" => {
                let mut ns = 0u128;
                contexts.with(scene, &mut |gl| {
                    let t = Instant::now();
                    (scene.draw)(gl, scene.size);
                    ns = t.elapsed().as_nanos();
                });
                ns.to_string()
            }
            "image" => {
                contexts.with(scene, &mut |gl| {
                    (scene.draw)(gl, scene.size);
                    std::fs::write(words[2], gl.read_rgba()).expect("write the image");
                });
                "ok".into()
            }
            _ => break,
        };
        let mut out = stdout.lock();
        let _ = writeln!(out, "{reply}");
        let _ = out.flush();
    }
}

// ---------------------------------------------------------------- driver

struct Worker {
    child: Child,
    input: ChildStdin,
    output: BufReader<ChildStdout>,
}

impl Worker {
    fn start(r: &Renderer) -> Worker {
        let mut cmd = Command::new(std::env::current_exe().expect("this executable"));
        cmd.arg("--worker").arg(if r.mesa { "mesa" } else { "gerel" });
        cmd.env_remove("LP_NUM_THREADS").env_remove("GALLIUM_DRIVER").env_remove("GEREL_THREADS");
        for (k, v) in r.env {
            cmd.env(k, v);
        }
        let mut child = cmd.stdin(Stdio::piped()).stdout(Stdio::piped()).spawn().expect("start a worker");
        let input = child.stdin.take().unwrap();
        let output = BufReader::new(child.stdout.take().unwrap());
        Worker { child, input, output }
    }

    fn ask(&mut self, request: &str) -> String {
        writeln!(self.input, "{request}").expect("worker alive");
        let mut line = String::new();
        self.output.read_line(&mut line).expect("worker answers");
        assert!(!line.is_empty(), "the worker died on {request:?}");
        line.trim().to_string()
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Median, min and max of frame times, in ms.
fn summary(times: &mut [f64]) -> (f64, f64, f64) {
    times.sort_by(f64::total_cmp);
    let n = times.len();
    let median = if n % 2 == 1 { times[n / 2] } else { (times[n / 2 - 1] + times[n / 2]) / 2.0 };
    (median, times[0], times[n - 1])
}

/// Against a reference image: differing pixels, max channel difference, PSNR (dB).
fn error(ours: &[u8], reference: &[u8]) -> (usize, u8, f64) {
    let (mut differing, mut max, mut sq) = (0, 0u8, 0f64);
    for (a, b) in ours.chunks(4).zip(reference.chunks(4)) {
        let d = a.iter().zip(b).map(|(x, y)| x.abs_diff(*y)).max().unwrap_or(0);
        differing += (d > 0) as usize;
        max = max.max(d);
        sq += a.iter().zip(b).take(3).map(|(x, y)| (*x as f64 - *y as f64).powi(2)).sum::<f64>();
    }
    let mse = sq / (ours.len() / 4 * 3).max(1) as f64;
    let psnr = if mse == 0.0 { f64::INFINITY } else { 10.0 * (255.0f64 * 255.0 / mse).log10() };
    (differing, max, psnr)
}

/// Against the exact image: RMSE and max error over RGB, in 8-bit units.
fn analytic_error(ours: &[u8], exact: &[[f64; 3]]) -> (f64, f64) {
    let (mut sq, mut max) = (0f64, 0f64);
    for (a, e) in ours.chunks(4).zip(exact) {
        for c in 0..3 {
            let d = (a[c] as f64 - e[c]).abs();
            sq += d * d;
            max = max.max(d);
        }
    }
    ((sq / (exact.len() * 3).max(1) as f64).sqrt(), max)
}

/// `--scenes` names a scene whole, by a prefix before `*` (`ladder_*`) or by
/// a suffix after it (`*.c`: the lecture programs).
fn selects(pattern: &str, name: &str) -> bool {
    if let Some(prefix) = pattern.strip_suffix('*') {
        name.starts_with(prefix)
    } else if let Some(suffix) = pattern.strip_prefix('*') {
        name.ends_with(suffix)
    } else {
        pattern == name
    }
}

/// Frame times (ms) of each renderer: warm-up, then `frames` rounds of one
/// frame per renderer in turn, each round starting one renderer later
/// (A B C D, B C D A, …). The rotation matters: with a fixed order the
/// first renderer's frame always came right after softpipe's long one, and
/// was measured 15–25% slower for it (the two gerel rows, swapped, swapped
/// which was slower: `fill` 7.2 ms first against 5.9 second). Frames are
/// [`FRAME_GAP`] apart.
fn interleaved(frame: &mut [Box<dyn FnMut() -> f64 + '_>], o: &Options) -> Vec<Vec<f64>> {
    for _ in 0..o.warmup {
        frame.iter_mut().for_each(|f| {
            f();
        });
    }
    let n = frame.len();
    let mut times = vec![Vec::new(); n];
    for round in 0..o.frames {
        for k in 0..n {
            let r = (round + k) % n;
            std::thread::sleep(FRAME_GAP);
            times[r].push(frame[r]());
        }
    }
    times
}

/// The pause before each measured frame: longer than gerel's workers spin
/// after a job (0.2 ms, `raster::workers`), so no renderer's threads are
/// still spinning from its frame on the cores the next renderer's frame
/// needs, and each frame starts with the renderer's threads idle, as an
/// interactive program's frames, milliseconds apart, do.
const FRAME_GAP: std::time::Duration = std::time::Duration::from_millis(1);

/// The table being written and the plot's points.
#[derive(Default)]
struct Report {
    table: String,
    points: Vec<plot::Point>,
}

impl Report {
    /// One row per renderer for a scene: times (ms, one list per renderer, in
    /// [`RENDERERS`] order), their final images, the exact image if any.
    fn rows(
        &mut self,
        scene: &'static str,
        size: (usize, usize),
        mut times: Vec<Vec<f64>>,
        images: &[Vec<u8>],
        exact: Option<&[[f64; 3]]>,
    ) {
        if self.table.is_empty() {
            self.table = "| scene | renderer | ms/frame median [min–max] | ratio to llvmpipe | pixels differing from llvmpipe \
                          | max diff | PSNR dB | RMSE vs exact | max err vs exact |\n|---|---|---|---|---|---|---|---|---|\n"
                .into();
        }
        let medians: Vec<(f64, f64, f64)> = times.iter_mut().map(|t| summary(t)).collect();
        let llvmpipe = medians[LLVMPIPE].0;
        for (i, r) in RENDERERS.iter().enumerate() {
            let (median, min, max) = medians[i];
            let (differing, max_diff, psnr) = error(&images[i], &images[LLVMPIPE]);
            let ratio = llvmpipe / median;
            let ratio = if i == LLVMPIPE {
                "1".to_string()
            } else {
                format!("{ratio:.2}× {}", if ratio >= 1.0 { "faster" } else { "slower" })
            };
            let (rmse, max_err) = match exact {
                Some(e) => {
                    let (rmse, max_err) = analytic_error(&images[i], e);
                    self.points.push(plot::Point { scene, renderer: r.name, ms: median, rmse });
                    (format!("{rmse:.3}"), format!("{max_err:.1}"))
                }
                None => ("–".into(), "–".into()),
            };
            let row = format!(
                "| {scene} {}×{} | {} | {median:.3} [{min:.3}–{max:.3}] | {ratio} | {differing} | {max_diff} | {psnr:.1} | {rmse} | {max_err} |\n",
                size.0, size.1, r.name
            );
            print!("{row}");
            self.table += &row;
        }
    }
}

/// A lecture program's frames on every renderer, interleaved, each renderer
/// its own process of the program; the rows are named `<program>.c`.
fn measure_program(program: &programs::Program, dir: &std::path::Path, o: &Options, report: &mut Report) {
    let mut running = Vec::new();
    for r in RENDERERS {
        let exe = if r.mesa { &program.mesa } else { &program.gerel };
        match programs::Running::start(exe, dir, r.env) {
            Some(p) => running.push(p),
            None => return eprintln!("gerel-bench: cannot start {}; skipped", exe.display()),
        }
    }
    let failed = std::cell::Cell::new(false);
    let mut frames: Vec<Box<dyn FnMut() -> f64 + '_>> = Vec::new();
    for p in running.iter_mut() {
        let failed = &failed;
        frames.push(Box::new(move || {
            p.frame().unwrap_or_else(|| {
                failed.set(true);
                f64::NAN
            })
        }));
    }
    let times = interleaved(&mut frames, o);
    drop(frames);
    let mut images = Vec::new();
    let mut size = (0, 0);
    for (p, r) in running.iter_mut().zip(RENDERERS) {
        let path = dir.join(format!("{}.{}.rgba", program.name, r.name.replace(' ', "_")));
        match p.image(&path) {
            Some((rgba, s)) if !failed.get() => {
                images.push(rgba);
                size = s;
            }
            _ => return eprintln!("gerel-bench: {} ended early on {}; skipped", program.name, r.name),
        }
    }
    let name: &'static str = format!("{}.c", program.name).leak();
    report.rows(name, size, times, &images, None);
}

struct Options {
    frames: usize,
    warmup: usize,
    scenes: Option<Vec<String>>,
    startup_runs: usize,
    out: PathBuf,
    /// `--window`: the programs in a real window instead (see window.rs).
    window: bool,
    /// `--frames` was given.
    frames_given: bool,
}

fn options() -> Options {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut o = Options {
        frames: 15,
        warmup: 2,
        scenes: None,
        startup_runs: 7,
        out: out_dir(),
        window: false,
        frames_given: false,
    };
    let mut i = 0;
    while i < args.len() {
        let value = args.get(i + 1).cloned().unwrap_or_default();
        match args[i].as_str() {
            "--frames" => {
                o.frames = value.parse().expect("--frames N");
                o.frames_given = true;
            }
            "--warmup" => o.warmup = value.parse().expect("--warmup N"),
            "--scenes" => o.scenes = Some(value.split(',').map(str::to_string).collect()),
            "--out" => o.out = PathBuf::from(value),
            "--startup" => o.startup_runs = value.parse().expect("--startup RUNS (0: skip)"),
            // Flags without a value (cargo bench passes --bench).
            "--bench" | "--window" => {
                o.window |= args[i] == "--window";
                i += 1;
                continue;
            }
            other => {
                let usage = "usage: gerel-bench [--frames N] [--warmup N] [--scenes a,b] [--startup RUNS] [--out DIR]\n       \
                             gerel-bench --window [--scenes light.c,teapot.c,glxgears] [--frames N]";
                if other == "--help" || other == "-h" {
                    println!("{usage}");
                    std::process::exit(0);
                }
                eprintln!("gerel-bench: unknown option {other}\n{usage}");
                std::process::exit(2);
            }
        }
        i += 2;
    }
    o.frames = o.frames.max(1);
    o
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.get(1).map(String::as_str) == Some("--worker") {
        return worker(args.get(2).map(String::as_str) == Some("mesa"));
    }
    let o = options();
    if o.window {
        std::fs::create_dir_all(&o.out).expect("the output directory");
        let programs = o.scenes.clone().unwrap_or_else(|| vec!["light.c".into(), "glxgears".into()]);
        let frames = if o.frames_given { o.frames } else { 200 };
        match window::run(&programs, frames, 3, &o.out) {
            Ok(table) => print!("{table}"),
            Err(e) => {
                eprintln!("gerel-bench --window: {e}");
                std::process::exit(1);
            }
        }
        return;
    }
    let scenes: Vec<scenes::Scene> = scenes::all()
        .into_iter()
        .filter(|s| o.scenes.as_ref().is_none_or(|names| names.iter().any(|n| selects(n, s.name))))
        .collect();
    let dir = o.out.clone();
    std::fs::create_dir_all(&dir).expect("the output directory");
    // First, while this process is small: a child's peak memory counts the
    // parent it was spawned from (see startup.rs).
    let startup = if o.startup_runs > 0 { startup::section(&dir, o.startup_runs) } else { None };
    let mut workers: Vec<Worker> = RENDERERS.iter().map(Worker::start).collect();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut report = Report::default();
    for scene in &scenes {
        let mut frames: Vec<Box<dyn FnMut() -> f64 + '_>> = Vec::new();
        for w in workers.iter_mut() {
            frames.push(Box::new(move || w.ask(&format!("frame {}", scene.name)).parse::<f64>().expect("ns") / 1e6));
        }
        let times = interleaved(&mut frames, &o);
        drop(frames);
        let images: Vec<Vec<u8>> = workers
            .iter_mut()
            .zip(RENDERERS)
            .map(|(w, r)| {
                let path = dir.join(format!("{}.{}.rgba", scene.name, r.name.replace(' ', "_")));
                w.ask(&format!("image {} {}", scene.name, path.display()));
                std::fs::read(&path).expect("worker image")
            })
            .collect();
        let exact = scene.ideal_sphere.then(|| scenes::analytic_sphere(scene.size));
        report.rows(scene.name, scene.size, times, &images, exact.as_deref());
    }
    drop(workers);
    let wanted =
        |stem: &str| o.scenes.as_ref().is_none_or(|names| names.iter().any(|n| selects(n, &format!("{stem}.c"))));
    for program in programs::build(&dir, &wanted) {
        measure_program(&program, &dir, &o, &mut report);
    }
    let Report { table, points } = report;
    let header = format!(
        "# gerel against Mesa 22.3.6 OSMesa\n\n{} frames per scene and renderer after {} warm-up, interleaved; \
         {threads} CPU threads available; gerel with its default threads (one per core: large draws' vertices in \
         pieces and their filled triangles in bands of rows on every thread, see `src/raster/workers.rs`) and with \
         `GEREL_THREADS=1`.\n\n",
        o.frames, o.warmup
    );
    if let Some(s) = &startup {
        print!("{s}");
    }
    std::fs::write(dir.join("results.md"), header + &table + startup.as_deref().unwrap_or("")).expect("results.md");
    if !points.is_empty() {
        let names: Vec<&str> = RENDERERS.iter().map(|r| r.name).collect();
        plot::write(&points, &names, scenes::SWEEP, &dir.join("error_vs_time"));
        println!("written {}", dir.join("error_vs_time.svg").display());
    }
    println!("written {}", dir.join("results.md").display());
}
