//! `wheelrail explore` in a real headless browser (issue 15 §4): Debian's `chromium`
//! driven by `chromedriver` through the W3C WebDriver protocol (JSON over HTTP, spoken
//! here over `std::net`, see `explore_common`). The test loads the page, moves the K
//! slider with the keyboard, waits for the plots to change, reads the plotted values and
//! compares them with the CLI's JSON for the same deck, enters a bad value and reads the
//! CLI's message on the page, measures the redraw times (change → drawn, reported on
//! stdout and in `target/explore/timings.json`) and saves a screenshot
//! `target/explore/page.png`.
//!
//! Without Chromium or chromedriver the test is skipped with a message, unless
//! `WHEELRAIL_TEST_STRICT=1` (set by `.ci/run`): then it fails.

mod explore_common;

use std::net::TcpListener;
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use explore_common::{cli, request, ServerProcess};
use serde_json::{json, Value};

const CHROMIUM: &str = "/usr/bin/chromium";
const CHROMEDRIVER: &str = "/usr/bin/chromedriver";

/// Where the artefacts go: `target/explore/`.
fn artefact_dir() -> PathBuf {
    let exe = PathBuf::from(env!("CARGO_BIN_EXE_wheelrail"));
    let target = exe
        .parent()
        .and_then(|p| p.parent())
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("target"));
    let d = target.join("explore");
    std::fs::create_dir_all(&d).expect("create target/explore");
    d
}

struct Driver {
    child: Child,
    addr: String,
    session: String,
}

impl Driver {
    fn start(profile: &std::path::Path) -> Driver {
        let port = TcpListener::bind("127.0.0.1:0")
            .and_then(|l| l.local_addr())
            .expect("a free port")
            .port();
        let child = Command::new(std::env::var("CHROMEDRIVER").unwrap_or(CHROMEDRIVER.into()))
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("start chromedriver");
        let addr = format!("127.0.0.1:{port}");
        let t0 = Instant::now();
        loop {
            if std::net::TcpStream::connect(&addr).is_ok() {
                let r = request(&addr, "GET", "/status", b"");
                if r.status == 200 && r.json()["value"]["ready"] == json!(true) {
                    break;
                }
            }
            assert!(
                t0.elapsed() < Duration::from_secs(30),
                "chromedriver did not start"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
        let mut d = Driver {
            child,
            addr,
            session: String::new(),
        };
        // flags that keep Chromium off the (closed) network, as root, without a GPU
        let caps = json!({"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {
                "binary": std::env::var("CHROMIUM").unwrap_or(CHROMIUM.into()),
                "args": ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                         "--no-first-run", "--disable-background-networking",
                         "--disable-component-update", "--disable-sync",
                         "--disable-dev-shm-usage", "--window-size=1400,2000",
                         format!("--user-data-dir={}", profile.display())]
            }
        }}});
        let v = d.call("POST", "/session", Some(caps));
        d.session = v["sessionId"]
            .as_str()
            .unwrap_or_else(|| panic!("no session: {v}"))
            .to_string();
        d
    }

    /// One WebDriver command; returns its `value`.
    fn call(&self, method: &str, path: &str, body: Option<Value>) -> Value {
        let b = body.map(|v| v.to_string()).unwrap_or_default();
        let r = request(&self.addr, method, path, b.as_bytes());
        let v = r.json();
        assert_eq!(r.status, 200, "WebDriver {method} {path}: {v}");
        v["value"].clone()
    }

    fn s(&self, rest: &str) -> String {
        format!("/session/{}{rest}", self.session)
    }

    fn exec(&self, script: &str) -> Value {
        self.call(
            "POST",
            &self.s("/execute/sync"),
            Some(json!({"script": script, "args": []})),
        )
    }

    fn element(&self, css: &str) -> String {
        let v = self.call(
            "POST",
            &self.s("/element"),
            Some(json!({"using": "css selector", "value": css})),
        );
        v.as_object()
            .and_then(|o| o.values().next())
            .and_then(|e| e.as_str())
            .unwrap_or_else(|| panic!("no element {css}: {v}"))
            .to_string()
    }

    fn keys(&self, element: &str, text: &str) {
        self.call(
            "POST",
            &self.s(&format!("/element/{element}/value")),
            Some(json!({ "text": text })),
        );
    }

    /// Wait until `script` returns true (30 s at most).
    fn wait(&self, script: &str, what: &str) {
        let t0 = Instant::now();
        while self.exec(script) != json!(true) {
            assert!(t0.elapsed() < Duration::from_secs(30), "timed out: {what}");
            std::thread::sleep(Duration::from_millis(20));
        }
    }
}

impl Drop for Driver {
    fn drop(&mut self) {
        if !self.session.is_empty() {
            let _ = request(&self.addr, "DELETE", &self.s(""), b"");
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn base64_decode(s: &str) -> Vec<u8> {
    let val = |c: u8| match c {
        b'A'..=b'Z' => Some(c - b'A'),
        b'a'..=b'z' => Some(c - b'a' + 26),
        b'0'..=b'9' => Some(c - b'0' + 52),
        b'+' => Some(62),
        b'/' => Some(63),
        _ => None,
    };
    let mut out = Vec::with_capacity(s.len() * 3 / 4);
    let (mut acc, mut bits) = (0u32, 0);
    for v in s.bytes().filter_map(val) {
        acc = (acc << 6) | v as u32;
        bits += 6;
        if bits >= 8 {
            bits -= 8;
            out.push((acc >> bits) as u8);
        }
    }
    out
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The redraw timings recorded by the page since index `from`.
fn timings(d: &Driver, kind: &str, from: usize) -> Vec<f64> {
    timings_of(d, kind, from, "total_ms")
}

/// One field (`total_ms`, `fetch_ms`: request to answer, `draw_ms`: answer to drawn).
fn timings_of(d: &Driver, kind: &str, from: usize, field: &str) -> Vec<f64> {
    d.exec(&format!(
        "return window.wheelrail.timings.{kind}.slice({from}).map(t => t.{field})"
    ))
    .as_array()
    .expect("timings")
    .iter()
    .filter_map(Value::as_f64)
    .collect()
}

const IDLE: &str = "return !!(window.wheelrail && window.wheelrail.ready.fig2 && window.wheelrail.ready.map && !window.wheelrail.busy())";

#[test]
fn the_page_in_headless_chromium() {
    let strict = std::env::var("WHEELRAIL_TEST_STRICT").is_ok_and(|v| v == "1");
    let chromium = std::env::var("CHROMIUM").unwrap_or(CHROMIUM.into());
    let driver = std::env::var("CHROMEDRIVER").unwrap_or(CHROMEDRIVER.into());
    let missing: Vec<&str> = [chromium.as_str(), driver.as_str()]
        .into_iter()
        .filter(|p| !std::path::Path::new(p).exists())
        .collect();
    if !missing.is_empty() {
        let msg = format!(
            "{} missing: apt-get install -y chromium chromium-driver (.ci/run does)",
            missing.join(", ")
        );
        assert!(!strict, "WHEELRAIL_TEST_STRICT=1 and {msg}");
        eprintln!("skipped: {msg}");
        return;
    }
    let out = artefact_dir();
    let profile = out.join("chromium-profile");
    let _ = std::fs::remove_dir_all(&profile);
    let srv = ServerProcess::start();
    let d = Driver::start(&profile);
    // WHEELRAIL_EXPLORE_ENCODING=json: the page's JSON transfer, to compare the timings
    let encoding = std::env::var("WHEELRAIL_EXPLORE_ENCODING").unwrap_or("f64".into());
    let page = format!("{}?encoding={encoding}", srv.url());
    d.call("POST", &d.s("/url"), Some(json!({ "url": page })));
    d.wait(IDLE, "the first drawing");

    // 1. move the K slider (keyboard: 10 × ArrowRight, 0.5 each: K 51 → 56); the plot changes
    let before = d.exec("return window.wheelrail.plots.p_n.data[1]");
    let slider = d.element("#ctl-contact-conformity");
    let n0 = timings(&d, "fig2", 0).len();
    for _ in 0..10 {
        d.keys(&slider, "\u{E014}");
        d.wait(IDLE, "redraw after a slider step");
    }
    d.wait(
        "return window.wheelrail.lastRequest.set['contact.conformity'] === 56",
        "K = 56 drawn",
    );
    let after = d.exec("return window.wheelrail.plots.p_n.data[1]");
    assert!(before != after, "the P′ plot did not change with K");
    let fig2_ms = timings(&d, "fig2", n0);
    // the page's redraws take the compact transfer (`"encoding": "f64"`, decoded to the
    // same numbers: compared with the CLI's JSON below)
    assert_eq!(
        d.exec("return window.wheelrail.timings.fig2.at(-1).encoding"),
        json!(encoding)
    );

    // 2. the plotted values equal the CLI's JSON for the same deck (to 1e-12: |z| in JS)
    let url = d
        .exec("return location.search")
        .as_str()
        .unwrap_or("")
        .to_string();
    assert!(
        url.contains("contact.conformity=56"),
        "state in the URL: {url}"
    );
    let (code, stdout, stderr) = cli(&[
        "--set",
        "contact.conformity=56",
        "response",
        "--json",
        "--model",
        "high-spin",
        "--freq",
        "20:2500:500",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let cli_json: Value = serde_json::from_str(&stdout).expect("CLI JSON");
    for q in [
        "p_n",
        "qx_n",
        "qy_n",
        "w2_m",
        "w3_m",
        "phi_rad",
        "r_theta_m",
        "w_w",
    ] {
        let plotted = d.exec(&format!("return window.wheelrail.plots.{q}.data"));
        let f = plotted[0].as_array().expect("x");
        let amp = plotted[1].as_array().expect("amplitude");
        let z = cli_json["response"][q].as_array().expect("CLI series");
        let cf = cli_json["frequency_hz"].as_array().expect("freqs");
        assert_eq!(f.len(), 500);
        assert!(
            f.iter().zip(cf).all(|(a, b)| a.as_f64() == b.as_f64()),
            "{q}: the plotted frequencies are not the CLI's"
        );
        for (a, c) in amp.iter().zip(z) {
            let want = c[0].as_f64().expect("re").hypot(c[1].as_f64().expect("im"));
            let got = a.as_f64().expect("plotted amplitude");
            assert!(
                (got - want).abs() <= 1e-12 * want,
                "{q}: plotted {got}, CLI {want}"
            );
        }
    }

    // 3. the map redraws when a key it depends on changes (friction: 5 steps)
    let m0 = timings(&d, "map", 0).len();
    let mu = d.element("#ctl-contact-friction");
    for _ in 0..5 {
        d.keys(&mu, "\u{E012}"); // ArrowLeft: μ − 0.01
        d.wait(IDLE, "redraw after a friction step");
    }
    let map_ms = timings(&d, "map", m0);
    assert_eq!(map_ms.len(), 5, "one map redraw per step");
    let points = d.exec("return window.wheelrail.timings.map.at(-1).points");
    assert_eq!(points, json!(81 * 500));

    // 4. a bad value shows the CLI's message
    let num = d.element("#ctl-contact-conformity-num");
    d.call(
        "POST",
        &d.s(&format!("/element/{num}/clear")),
        Some(json!({})),
    );
    d.keys(&num, "0.5\u{E004}"); // Tab: the change event
    d.wait(
        "return document.getElementById('error').textContent.length > 0",
        "the error message",
    );
    let shown = d.exec("return document.getElementById('error').textContent");
    let (code, _, stderr) = cli(&["--set", "contact.conformity=0.5", "response", "--json"]);
    assert_eq!(code, 2);
    assert_eq!(
        shown.as_str().map(|s| format!("{s}\n")),
        Some(stderr.clone())
    );

    // 5. screenshot and timings as artefacts
    let png = d.call("GET", &d.s("/screenshot"), None);
    let bytes = base64_decode(png.as_str().expect("base64 PNG"));
    assert_eq!(&bytes[1..4], b"PNG");
    std::fs::write(out.join("page.png"), &bytes).expect("write page.png");
    let part = |kind: &str, from: usize, field: &str| median(timings_of(&d, kind, from, field));
    let report = json!({
        "fig2_ms": fig2_ms, "fig2_median_ms": median(fig2_ms.clone()), "fig2_points": 500,
        "fig2_fetch_median_ms": part("fig2", n0, "fetch_ms"),
        "fig2_draw_median_ms": part("fig2", n0, "draw_ms"),
        "map_ms": map_ms, "map_median_ms": median(map_ms.clone()), "map_points": 81 * 500,
        "map_fetch_median_ms": part("map", m0, "fetch_ms"),
        "map_draw_median_ms": part("map", m0, "draw_ms"),
        // the fetch split: body (request → whole answer), parse, server (its own time), bytes
        "fig2_head_median_ms": part("fig2", n0, "head_ms"),
        "fig2_body_median_ms": part("fig2", n0, "body_ms"),
        "fig2_parse_median_ms": part("fig2", n0, "parse_ms"),
        "fig2_server_median_ms": part("fig2", n0, "server_ms"),
        "fig2_bytes": part("fig2", n0, "bytes"),
        "map_head_median_ms": part("map", m0, "head_ms"),
        "map_body_median_ms": part("map", m0, "body_ms"),
        "map_parse_median_ms": part("map", m0, "parse_ms"),
        "map_server_median_ms": part("map", m0, "server_ms"),
        "map_bytes": part("map", m0, "bytes"),
        "encoding": encoding,
        "profile": if cfg!(debug_assertions) { "dev" } else { "release" },
    });
    std::fs::write(out.join("timings.json"), report.to_string()).expect("write timings");
    println!("explore redraw timings (change → drawn): {report}");
    // a coarse guard against a pathological slowdown; the targets (50 ms, 100 ms) are
    // reported, not asserted, on a shared 2-core machine
    assert!(
        median(fig2_ms) < 1000.0 && median(map_ms) < 2000.0,
        "{report}"
    );
    let _ = std::fs::remove_dir_all(&profile);
}
