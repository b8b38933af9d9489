//! `gerel-bench --window`: lecture programs in a real X window, gerel against
//! Mesa + freeglut, the same binary on both sides. Each program is built once
//! against the system's headers and libraries (`-lglut -lGLU -lGL`) with the
//! frame timer of `window_frames.c`, and run as it is (Mesa's GLX, llvmpipe,
//! freeglut) and through `gerel dropin` (gerel for all three), alternately.
//! A frame is the display callback with the present it asks for
//! (`glutSwapBuffers`, or `glFlush` in a single-buffered window) and a
//! `glFinish`. `glxgears` (mesa-utils), when named among the programs, is
//! run on both sides as well, at the frame rate it prints (about 45 s).
//! Without `DISPLAY`, an Xvfb of its own is started.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// An X server started for the run, stopped when dropped.
struct OwnServer(Child);

impl Drop for OwnServer {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// `DISPLAY` if set, else a new Xvfb (`None` when there is neither).
fn display() -> Option<(String, Option<OwnServer>)> {
    if let Ok(d) = std::env::var("DISPLAY")
        && !d.is_empty()
    {
        return Some((d, None));
    }
    let n = (90..200).find(|n| !Path::new(&format!("/tmp/.X11-unix/X{n}")).exists())?;
    let name = format!(":{n}");
    let child = Command::new("Xvfb")
        .args([name.as_str(), "-screen", "0", "1920x1080x24", "-nolisten", "tcp"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .ok()?;
    let server = OwnServer(child);
    let started = Instant::now();
    while !Path::new(&format!("/tmp/.X11-unix/X{n}")).exists() {
        if started.elapsed() > Duration::from_secs(10) {
            return None;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    Some((name, Some(server)))
}

/// The directory of `gerel dropin`, built for this profile.
fn dropin() -> Option<PathBuf> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::current_exe().ok()?.parent()?.to_path_buf();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut build = Command::new(&cargo);
    build.args(["build", "--quiet", "-p", "gerel", "--lib", "--bin", "gerel", "--manifest-path"]);
    build.arg(root.join("Cargo.toml"));
    if dir.file_name().is_some_and(|n| n == "release") {
        build.arg("--release");
    }
    if !build.status().is_ok_and(|s| s.success()) {
        return None;
    }
    let out = Command::new(dir.join("gerel")).arg("dropin").output().ok()?;
    let path = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
    path.is_dir().then_some(path)
}

/// `c_examples/<name>` built with the frame timer against the system's GL.
fn build(name: &str, out: &Path) -> Option<PathBuf> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let here = root.join("src/bin/gerel-bench");
    let stem = name.trim_end_matches(".c");
    let (timer, program, exe) =
        (out.join("window_frames.o"), out.join(format!("{stem}.window.o")), out.join(format!("{stem}-window")));
    // Objects before the libraries they need.
    let cc = |files: &[&Path], args: &[&str]| {
        Command::new("cc").args(["-std=c99", "-O2"]).args(files).args(args).status().is_ok_and(|s| s.success())
    };
    let (timer_s, program_s, exe_s) = (timer.to_string_lossy(), program.to_string_lossy(), exe.to_string_lossy());
    // The timer is compiled apart: the renaming header must not reach it.
    let ok = cc(&[&here.join("window_frames.c")], &["-D_POSIX_C_SOURCE=199309L", "-c", "-o", &timer_s])
        && cc(
            &[&root.join("c_examples").join(name)],
            &["-include", &here.join("window_frames.h").to_string_lossy(), "-c", "-o", &program_s],
        )
        && cc(&[&program, &timer], &["-o", &exe_s, "-lglut", "-lGLU", "-lGL", "-lm"]);
    ok.then_some(exe)
}

/// One side: how to run a program on it.
struct Side {
    /// `LD_LIBRARY_PATH` (gerel's drop-in directory), or none for Mesa.
    library_path: Option<PathBuf>,
}

impl Side {
    fn command(&self, exe: &Path, display: &str) -> Command {
        let mut cmd = Command::new(exe);
        cmd.env("DISPLAY", display).env_remove("GEREL_HEADLESS").env_remove("LP_NUM_THREADS");
        cmd.env_remove("GALLIUM_DRIVER").env_remove("GEREL_FRAMES");
        match &self.library_path {
            Some(p) => cmd.env("LD_LIBRARY_PATH", p),
            None => cmd.env_remove("LD_LIBRARY_PATH"),
        };
        cmd
    }

    /// The frame times (ms) of one run of `exe`.
    fn frames(&self, exe: &Path, display: &str, frames: usize) -> Vec<f64> {
        let mut cmd = self.command(exe, display);
        cmd.env("BENCH_FRAMES", frames.to_string()).env("BENCH_WARMUP", "20").stderr(Stdio::null());
        let Ok(out) = cmd.output() else { return Vec::new() };
        String::from_utf8_lossy(&out.stdout)
            .lines()
            .filter_map(|l| l.strip_prefix("window-frame ")?.trim().parse::<f64>().ok())
            .map(|ns| ns / 1e6)
            .collect()
    }

    /// glxgears' frames per second over its second five-second report.
    fn gears(&self, display: &str) -> Option<f64> {
        let mut cmd = self.command(Path::new("glxgears"), display);
        let out = cmd.stderr(Stdio::null()).args(["-geometry", "300x300+0+0"]);
        let mut child = out.stdout(Stdio::piped()).spawn().ok()?;
        std::thread::sleep(Duration::from_millis(10_800));
        let _ = child.kill();
        let out = child.wait_with_output().ok()?;
        let text = String::from_utf8_lossy(&out.stdout);
        let mut fps = text.lines().filter_map(|l| l.split("= ").nth(1)?.split_whitespace().next()?.parse().ok());
        fps.next_back()
    }
}

/// "1.53× faster", "0.84× slower".
fn ratio(r: f64) -> String {
    format!("{r:.2}× {}", if r >= 1.0 { "faster" } else { "slower" })
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() { f64::NAN } else { v[v.len() / 2] }
}

/// Run the window benchmark; the table (also written to `out/window.md`).
pub fn run(programs: &[String], frames: usize, rounds: usize, out: &Path) -> Result<String, String> {
    let (display, _server) = display().ok_or("no DISPLAY and no Xvfb to start")?;
    let gerel = dropin().ok_or("cannot build gerel's drop-in libraries")?;
    let sides = [Side { library_path: Some(gerel) }, Side { library_path: None }];
    let mut table = format!(
        "# In a window: gerel against Mesa 22.3.6 + freeglut 3.4\n\n\
         Xvfb `{display}`; each program built once against the system's GL, GLU and freeglut with a frame \
         timer (display callback + its present + `glFinish`), run on Mesa (GLX, llvmpipe, default threads) \
         and through `gerel dropin`, alternately, {rounds} runs of {frames} frames each after 20 warm-up \
         frames; median of all frames.\n\n\
         | program | gerel ms/frame | Mesa ms/frame | gerel against Mesa |\n|---|---|---|---|\n"
    );
    for name in programs.iter().filter(|p| p.as_str() != "glxgears") {
        let Some(exe) = build(name, out) else {
            eprintln!("gerel-bench: cannot build {name} against -lglut -lGLU -lGL; skipped");
            continue;
        };
        let mut times = [Vec::new(), Vec::new()];
        for _ in 0..rounds {
            for (side, t) in sides.iter().zip(times.iter_mut()) {
                t.extend(side.frames(&exe, &display, frames));
            }
        }
        let [g, m] = [median(&mut times[0]), median(&mut times[1])];
        table += &format!("| {name} | {g:.3} | {m:.3} | {} |\n", ratio(m / g));
    }
    let gears = Command::new("glxgears").arg("-help").stdout(Stdio::null()).stderr(Stdio::null()).status().is_ok();
    if programs.iter().any(|p| p == "glxgears") && gears {
        let mut fps = [Vec::new(), Vec::new()];
        for _ in 0..rounds.min(2) {
            for (side, f) in sides.iter().zip(fps.iter_mut()) {
                f.extend(side.gears(&display));
            }
        }
        let [g, m] = [median(&mut fps[0]), median(&mut fps[1])];
        table += &format!(
            "\n| glxgears 300×300 | gerel frames/s | Mesa frames/s | gerel against Mesa |\n|---|---|---|---|\n\
             | glxgears | {g:.0} | {m:.0} | {} |\n",
            ratio(g / m)
        );
    }
    std::fs::write(out.join("window.md"), &table).map_err(|e| e.to_string())?;
    Ok(table)
}
