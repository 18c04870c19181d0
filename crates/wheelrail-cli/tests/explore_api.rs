//! `wheelrail explore`'s JSON API without a browser (issue 15 §4): every endpoint answers
//! with exactly the bytes of the CLI's `--json` output for the same deck; bad input gives
//! HTTP 400 with the CLI's message; bad JSON, unknown keys, oversize bodies, unknown
//! commands and methods are refused; concurrent requests give the serial answers.

mod explore_common;

use explore_common::{cli, post, request, ServerProcess};
use serde_json::json;

/// (endpoint, request body, the equivalent command line).
fn cases() -> Vec<(&'static str, serde_json::Value, Vec<&'static str>)> {
    vec![
        ("contact", json!({}), vec!["contact", "--json"]),
        (
            "deck",
            json!({"set": {"support.pad": "hard"}}),
            vec!["--set", "support.pad=hard", "deck", "--json"],
        ),
        (
            "contact",
            json!({"preset": "paper-1997", "set": {"contact.conformity": 21}}),
            vec![
                "--preset",
                "paper-1997",
                "--set",
                "contact.conformity=21",
                "contact",
                "--json",
            ],
        ),
        (
            "receptance",
            json!({"freq": "20:2500:40"}),
            vec!["receptance", "--json", "--freq", "20:2500:40"],
        ),
        (
            "creep",
            json!({"model": "low-spin", "freq_hz": 250.0}),
            vec!["creep", "--json", "--model", "low-spin", "--freq-hz", "250"],
        ),
        (
            "response",
            json!({"model": "high-spin", "set": {"contact.conformity": 21, "support.pad": "hard"}, "freq": "20:2500:50"}),
            vec![
                "--set",
                "contact.conformity=21",
                "--set",
                "support.pad=hard",
                "response",
                "--json",
                "--model",
                "high-spin",
                "--freq",
                "20:2500:50",
            ],
        ),
        (
            "response",
            json!({"model": "two-point", "freq": "20:2500:30", "freq_linear": true}),
            vec![
                "response",
                "--json",
                "--model",
                "two-point",
                "--freq",
                "20:2500:30",
                "--freq-linear",
            ],
        ),
        (
            "response",
            json!({"model": "low-spin", "deck": "[contact]\nfriction = 0.3\n", "freq": "20:2500:30"}),
            vec![
                "--set",
                "contact.friction=0.3",
                "response",
                "--json",
                "--model",
                "low-spin",
                "--freq",
                "20:2500:30",
            ],
        ),
        (
            "response",
            json!({"deck": {"ripple": {"rotation_rad": -3.3e-4}}, "freq": "20:2500:30"}),
            vec![
                "--set",
                "ripple.rotation_rad=-3.3e-4",
                "response",
                "--json",
                "--freq",
                "20:2500:30",
            ],
        ),
        (
            "wear-modes",
            json!({"freq": "20:2500:30"}),
            vec!["wear-modes", "--json", "--freq", "20:2500:30"],
        ),
        // a list of frequencies (issue 11 §3), as the command line's --freq F1,F2,...
        (
            "response",
            json!({"model": "high-spin", "freq": "100,500,1650"}),
            vec![
                "response",
                "--json",
                "--model",
                "high-spin",
                "--freq",
                "100,500,1650",
            ],
        ),
        (
            "stability",
            json!({"models": ["high-spin"], "max_freq_hz": 2000.0}),
            vec![
                "stability",
                "--json",
                "--model",
                "high-spin",
                "--max-freq-hz",
                "2000",
            ],
        ),
    ]
}

#[test]
fn every_endpoint_returns_the_cli_json_byte_for_byte() {
    let srv = ServerProcess::start();
    for (cmd, body, args) in cases() {
        let r = post(&srv.addr, cmd, &body);
        assert_eq!(r.status, 200, "{cmd} {body}: {}", r.text());
        assert_eq!(
            r.header("content-type"),
            Some("application/json; charset=utf-8")
        );
        let (code, stdout, stderr) = cli(&args);
        assert_eq!(code, 0, "{args:?}: {stderr}");
        // the server answers compact JSON; indented as the CLI indents it, it is the
        // CLI's text byte for byte (same keys in the same order, same digits)
        let pretty = serde_json::to_string_pretty(&r.json()).expect("re-serialise");
        assert_eq!(
            format!("{pretty}\n"),
            stdout,
            "{cmd} {body} differs from `wheelrail {}`",
            args.join(" ")
        );
        assert!(
            !r.text().contains("\n  "),
            "{cmd}: the answer is not compact"
        );
    }
}

#[test]
fn growth_map_is_the_response_w_at_each_conformity() {
    // Re W′ of the map at K = 21 equals `response --json` Re w_w at K = 21 (the same
    // model evaluated through the growth map's shared rail receptances), to 1e-12.
    let srv = ServerProcess::start();
    let r = post(
        &srv.addr,
        "growth-map",
        &json!({"freq": "20:2500:40", "ks": "11:31:3"}),
    );
    assert_eq!(r.status, 200, "{}", r.text());
    let v = r.json();
    assert_eq!(v["conformity"], json!([11.0, 21.0, 31.0]));
    assert_eq!(v["model"], "high-spin");
    let (_, stdout, _) = cli(&[
        "--set",
        "contact.conformity=21",
        "response",
        "--json",
        "--freq",
        "20:2500:40",
    ]);
    let resp: serde_json::Value = serde_json::from_str(&stdout).expect("json");
    assert_eq!(v["frequency_hz"], resp["frequency_hz"]);
    let w = resp["response"]["w_w"].as_array().expect("w_w");
    let row = v["re_w_w"][1].as_array().expect("row");
    assert_eq!(w.len(), row.len());
    for (a, b) in w.iter().zip(row) {
        let (a, b) = (a[0].as_f64().expect("re"), b.as_f64().expect("map"));
        assert!((a - b).abs() <= 1e-12 * a.abs().max(1e-30), "{a} vs {b}");
    }
}

#[test]
fn growth_map_of_the_two_point_model_is_its_response_w() {
    // the two-point map uses the two-point law: Re(W′_A + W′_B) of the map at K = 21 equals
    // `response --model two-point --json` Re w_w at K = 21, to 1e-12 of the row's largest
    let srv = ServerProcess::start();
    let r = post(
        &srv.addr,
        "growth-map",
        &json!({"model": "two-point", "freq": "20:2500:40", "ks": "11:31:3"}),
    );
    assert_eq!(r.status, 200, "{}", r.text());
    let v = r.json();
    assert_eq!(v["model"], "two-point");
    let (_, stdout, _) = cli(&[
        "--set",
        "contact.conformity=21",
        "response",
        "--model",
        "two-point",
        "--json",
        "--freq",
        "20:2500:40",
    ]);
    let resp: serde_json::Value = serde_json::from_str(&stdout).expect("json");
    let w = resp["response"]["w_w"].as_array().expect("w_w");
    let row = v["re_w_w"][1].as_array().expect("row");
    assert_eq!(w.len(), row.len());
    let re: Vec<f64> = w.iter().map(|a| a[0].as_f64().expect("re")).collect();
    let scale = re.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    for (a, b) in re.iter().zip(row) {
        let b = b.as_f64().expect("map");
        assert!((a - b).abs() <= 1e-12 * scale, "{a} vs {b}");
    }
}

#[test]
fn deck_toml_is_the_cli_deck_text() {
    let srv = ServerProcess::start();
    let r = post(&srv.addr, "deck-toml", &json!({"preset": "paper-1997"}));
    assert_eq!(r.status, 200, "{}", r.text());
    let (code, stdout, _) = cli(&["--preset", "paper-1997", "deck"]);
    assert_eq!(code, 0);
    assert_eq!(r.json()["toml"].as_str(), Some(stdout.as_str()));
}

#[test]
fn fields_keep_a_subset_of_the_same_json() {
    let srv = ServerProcess::start();
    let body = json!({"freq": "20:2500:20"});
    let full = post(&srv.addr, "response", &body).json();
    let mut sub_body = body.clone();
    sub_body["fields"] = json!(["frequency_hz", "response"]);
    let sub = post(&srv.addr, "response", &sub_body).json();
    let keys: Vec<&String> = sub.as_object().expect("object").keys().collect();
    assert_eq!(keys, ["frequency_hz", "response"]);
    assert_eq!(sub["response"], full["response"]);
    assert_eq!(sub["frequency_hz"], full["frequency_hz"]);
    // every key asked alone is the full answer's value (`response` builds only those)
    for key in full.as_object().expect("object").keys() {
        sub_body["fields"] = json!([key]);
        let one = post(&srv.addr, "response", &sub_body).json();
        assert_eq!(one.as_object().map(|m| m.len()), Some(1), "{key}");
        assert_eq!(one[key], full[key], "{key}");
    }
    sub_body["fields"] = json!(["nope"]);
    let r = post(&srv.addr, "response", &sub_body);
    assert_eq!(r.status, 400);
    assert!(r.text().contains("`nope` is not a key"), "{}", r.text());
}

#[test]
fn bad_input_is_400_with_the_cli_message() {
    let srv = ServerProcess::start();
    let cases: Vec<(&str, serde_json::Value, Vec<&str>)> = vec![
        (
            "response",
            json!({"set": {"contact.conformity": 0.5}}),
            vec!["--set", "contact.conformity=0.5", "response", "--json"],
        ),
        (
            "response",
            json!({"set": {"contact.no_such_key": 1}}),
            vec!["--set", "contact.no_such_key=1", "response", "--json"],
        ),
        (
            "response",
            json!({"freq": "20:10:5"}),
            vec!["response", "--json", "--freq", "20:10:5"],
        ),
        (
            "creep",
            json!({"freq_hz": -5.0}),
            vec!["creep", "--json", "--freq-hz", "-5"],
        ),
        (
            "contact",
            json!({"preset": "nope"}),
            vec!["--preset", "nope", "contact", "--json"],
        ),
        (
            "stability",
            json!({"max_freq_hz": 5.0}),
            vec!["stability", "--json", "--max-freq-hz", "5"],
        ),
    ];
    for (cmd, body, args) in cases {
        let r = post(&srv.addr, cmd, &body);
        assert_eq!(r.status, 400, "{cmd} {body}: {}", r.text());
        let (code, _, stderr) = cli(&args);
        assert_eq!(code, 2, "{args:?}");
        let msg = r.json()["error"].as_str().expect("error").to_string();
        assert_eq!(format!("error: {msg}\n"), stderr, "{cmd} {body}");
    }
    // a deck given as TOML text points into the text, as for a file
    let r = post(
        &srv.addr,
        "contact",
        &json!({"deck": "[contact]\nfriction = 5\n"}),
    );
    assert_eq!(r.status, 400);
    let msg = r.json()["error"].as_str().expect("error").to_string();
    assert!(
        msg.contains("contact.friction") && msg.contains("<request deck>:2"),
        "{msg}"
    );
}

#[test]
fn bad_requests_are_refused_with_a_reason() {
    let srv = ServerProcess::start();
    let cases: Vec<(&str, &[u8], u16, &str)> = vec![
        ("/api/response", b"{not json", 400, "bad JSON request"),
        (
            "/api/response",
            b"{\"bogus\": 1}",
            400,
            "unknown field `bogus`",
        ),
        (
            "/api/response",
            b"{\"freq_hz\": 100}",
            400,
            "`freq_hz` does not apply to `response`",
        ),
        (
            "/api/response",
            b"{\"set\": {\"contact.conformity\": [1]}}",
            400,
            "needs a number or a string",
        ),
        (
            "/api/response",
            b"{\"model\": \"rigid\"}",
            400,
            "unknown model `rigid`",
        ),
        (
            "/api/response",
            b"{\"freq\": \"20:2500:100000\"}",
            400,
            "at most 20000",
        ),
        (
            "/api/growth-map",
            b"{\"ks\": \"20:100:1000\"}",
            400,
            "N out of range",
        ),
        (
            "/api/frobnicate",
            b"{}",
            404,
            "unknown command `frobnicate`",
        ),
    ];
    for (path, body, status, needle) in cases {
        let r = request(&srv.addr, "POST", path, body);
        assert_eq!(
            r.status,
            status,
            "{path} {}: {}",
            String::from_utf8_lossy(body),
            r.text()
        );
        let msg = r.json()["error"].as_str().expect("error").to_string();
        assert!(msg.contains(needle), "{path}: {msg:?} lacks {needle:?}");
    }
    // oversize body: 413 before any computation
    let big = vec![b' '; (1 << 20) + 10];
    let r = request(&srv.addr, "POST", "/api/response", &big);
    assert_eq!(r.status, 413, "{}", r.text());
    // the API wants POST; pages want GET
    assert_eq!(request(&srv.addr, "GET", "/api/response", b"").status, 405);
    assert_eq!(request(&srv.addr, "POST", "/", b"").status, 405);
    assert_eq!(request(&srv.addr, "GET", "/nothing-here", b"").status, 404);
    // the page and its embedded assets
    let page = request(&srv.addr, "GET", "/", b"");
    assert_eq!(page.status, 200);
    assert!(page.text().contains("app.js"));
    for a in [
        "app.js",
        "app.css",
        "uPlot.iife.min.js",
        "uPlot.min.css",
        "uPlot.LICENSE.txt",
    ] {
        let r = request(&srv.addr, "GET", &format!("/assets/{a}"), b"");
        assert_eq!(r.status, 200, "{a}");
        assert!(!r.body.is_empty(), "{a}");
    }
    let schema = request(&srv.addr, "GET", "/api/schema", b"").json();
    let keys: Vec<&str> = schema["params"]
        .as_array()
        .expect("params")
        .iter()
        .filter_map(|p| p["key"].as_str())
        .collect();
    assert!(keys.contains(&"contact.conformity") && keys.contains(&"support.pad"));
}

#[test]
fn concurrent_requests_equal_serial_ones() {
    let srv = ServerProcess::start();
    let bodies: Vec<(&str, serde_json::Value)> = (0..12)
        .map(|i| {
            let cmd = if i % 3 == 0 { "growth-map" } else { "response" };
            let body = if cmd == "growth-map" {
                json!({"freq": "20:2500:60", "ks": format!("{}:{}:5", 20 + i, 60 + i)})
            } else {
                json!({"set": {"contact.conformity": 20 + 3 * i}, "freq": "20:2500:80",
                       "model": if i % 2 == 0 { "low-spin" } else { "high-spin" }})
            };
            (cmd, body)
        })
        .collect();
    let serial: Vec<Vec<u8>> = bodies
        .iter()
        .map(|(c, b)| post(&srv.addr, c, b).body)
        .collect();
    let addr = srv.addr.clone();
    let parallel: Vec<Vec<u8>> = std::thread::scope(|s| {
        let hs: Vec<_> = bodies
            .iter()
            .map(|(c, b)| {
                let addr = addr.clone();
                s.spawn(move || post(&addr, c, b).body)
            })
            .collect();
        hs.into_iter().map(|h| h.join().expect("thread")).collect()
    });
    for (i, (a, b)) in serial.iter().zip(parallel.iter()).enumerate() {
        assert!(!a.is_empty());
        assert_eq!(a, b, "request {i} differs when concurrent");
    }
}

#[test]
fn requests_above_the_rate_get_429() {
    // --rate 5: a bucket of 10; 60 quick requests cannot all pass (unless they took over
    // 10 s), the first ones do
    let srv = ServerProcess::start_with(&["--rate", "5"]);
    let codes: Vec<u16> = (0..60)
        .map(|_| post(&srv.addr, "deck", &json!({})).status)
        .collect();
    assert!(codes[..5].iter().all(|&c| c == 200), "{codes:?}");
    let limited = codes.iter().filter(|&&c| c == 429).count();
    assert!(limited >= 10, "{codes:?}");
    assert!(codes.iter().all(|&c| c == 200 || c == 429), "{codes:?}");
}

/// An `"encoding": "f64"` answer read by a decoder written here from the layout documented
/// in `wheelrail_io::outputs::f64_columns`: u32 LE header length, JSON header, zero padding
/// to a multiple of 8, little-endian binary64 values.
fn decode_f64(b: &[u8]) -> serde_json::Value {
    let h = u32::from_le_bytes(b[..4].try_into().expect("4 bytes")) as usize;
    let head: serde_json::Value = serde_json::from_slice(&b[4..4 + h]).expect("header JSON");
    let start = (4 + h).div_ceil(8) * 8;
    assert!(b[4 + h..start].iter().all(|&z| z == 0), "zero padding");
    assert_eq!((b.len() - start) % 8, 0, "whole values");
    let vals: Vec<f64> = b[start..]
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
        .collect();
    fn nest(shape: &[u64], vals: &[f64]) -> serde_json::Value {
        match shape {
            [] => json!(vals[0]),
            [n, rest @ ..] => {
                let w = rest.iter().product::<u64>() as usize;
                (0..*n as usize)
                    .map(|i| nest(rest, &vals[i * w..]))
                    .collect()
            }
        }
    }
    fn build(v: &serde_json::Value, vals: &[f64]) -> serde_json::Value {
        match v {
            serde_json::Value::Object(m) if m.contains_key("$f64") => {
                let o = m["$f64"].as_u64().expect("offset") as usize;
                let shape: Vec<u64> = m["shape"]
                    .as_array()
                    .expect("shape")
                    .iter()
                    .map(|d| d.as_u64().expect("dimension"))
                    .collect();
                nest(&shape, &vals[o..])
            }
            serde_json::Value::Object(m) => serde_json::Value::Object(
                m.iter().map(|(k, x)| (k.clone(), build(x, vals))).collect(),
            ),
            serde_json::Value::Array(a) => a.iter().map(|x| build(x, vals)).collect(),
            other => other.clone(),
        }
    }
    build(&head, &vals)
}

/// Every number of `a` and `b` at the same place, bit for bit (and the rest equal).
fn same_bits(a: &serde_json::Value, b: &serde_json::Value, at: &str) {
    use serde_json::Value as V;
    match (a, b) {
        (V::Number(x), V::Number(y)) if x.is_f64() => {
            assert!(y.is_f64(), "{at}: {x} vs {y}");
            let (x, y) = (x.as_f64().expect("f64"), y.as_f64().expect("f64"));
            assert_eq!(x.to_bits(), y.to_bits(), "{at}: {x} vs {y}");
        }
        (V::Array(x), V::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{at}");
            for (i, (p, q)) in x.iter().zip(y).enumerate() {
                same_bits(p, q, &format!("{at}[{i}]"));
            }
        }
        (V::Object(x), V::Object(y)) => {
            assert_eq!(
                x.keys().collect::<Vec<_>>(),
                y.keys().collect::<Vec<_>>(),
                "{at}"
            );
            for (k, p) in x {
                same_bits(p, &y[k], &format!("{at}.{k}"));
            }
        }
        _ => assert_eq!(a, b, "{at}"),
    }
}

/// `"encoding": "f64"` is the JSON answer itself, every number bit for bit, in fewer
/// bytes; `"encoding": "json"` is the default's bytes; any other encoding is refused.
#[test]
fn f64_encoding_is_the_json_answer() {
    let srv = ServerProcess::start();
    let fields = json!(["model", "frequency_hz", "response", "units", "verdict"]);
    for (cmd, body) in [
        ("response", json!({"freq": "20:2500:60", "fields": fields})),
        (
            "response",
            json!({"model": "two-point", "freq": "20:2500:25"}),
        ),
        ("growth-map", json!({"freq": "20:2500:40", "ks": "20:40:5"})),
        ("receptance", json!({"freq": "20:2500:12"})),
        ("contact", json!({"set": {"contact.conformity": 33}})),
    ] {
        let plain = post(&srv.addr, cmd, &body);
        assert_eq!(plain.status, 200, "{cmd}: {}", plain.text());
        let mut b = body.clone();
        b["encoding"] = json!("json");
        let same = post(&srv.addr, cmd, &b);
        assert_eq!(same.body, plain.body, "{cmd}: \"json\" is the default");
        b["encoding"] = json!("f64");
        let r = post(&srv.addr, cmd, &b);
        assert_eq!(r.status, 200, "{cmd}: {}", r.text());
        assert_eq!(
            r.header("content-type"),
            Some("application/x-wheelrail-f64")
        );
        let v = decode_f64(&r.body);
        same_bits(&v, &plain.json(), cmd);
        if cmd != "contact" {
            assert!(r.body.len() < plain.body.len(), "{cmd}: fewer bytes");
        }
    }
    let r = post(&srv.addr, "response", &json!({"encoding": "f32"}));
    assert_eq!(r.status, 400);
    assert_eq!(
        r.json()["error"],
        json!("encoding: `f32` is not known; allowed: json, f64")
    );
    // errors stay JSON
    let r = post(
        &srv.addr,
        "response",
        &json!({"encoding": "f64", "set": {"contact.conformity": 0.5}}),
    );
    assert_eq!(r.status, 400);
    assert!(r.json()["error"].is_string());
}
