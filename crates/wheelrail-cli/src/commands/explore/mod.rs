//! `wheelrail explore`: the model live in the browser (issue 15). A small HTTP server
//! (tiny_http, blocking, a few worker threads) serving one embedded page and the JSON API
//! of [`api`]; bound to 127.0.0.1 unless `--host` says otherwise; Ctrl-C stops it.
//!
//! Routes: `GET /` (the page), `GET /assets/NAME` (embedded files), `GET /api/schema` (the
//! deck schema, for the page's controls), `POST /api/<command>` ([`api::COMMANDS`]).
//! Limits: request bodies up to [`MAX_BODY_BYTES`] (413 beyond), at most `--rate` API
//! requests per second on average (default [`RATE_PER_S`]) with bursts of twice that (429
//! beyond), grids as in [`api`].

pub mod api;
mod assets;

use std::io::Read;
use std::net::IpAddr;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use tiny_http::{Header, Method, Response, Server};

use crate::output::{errln, outln};
use crate::{CliError, DeckArgs};

/// Largest request body (bytes).
pub const MAX_BODY_BYTES: usize = 1 << 20;
/// Default sustained API request rate (per second); bursts of twice this pass.
pub const RATE_PER_S: f64 = 100.0;
/// Worker threads answering requests (each computation also uses rayon's pool).
const WORKERS: usize = 4;

/// Serve the model in the browser: the page and the JSON API.
#[derive(clap::Args, Debug)]
pub struct ExploreCmd {
    /// TCP port (0: any free port; the URL printed names it).
    #[arg(long, default_value_t = 8080)]
    port: u16,
    /// Address to bind; anything but a loopback address exposes the server to the network.
    #[arg(long, default_value = "127.0.0.1")]
    host: String,
    /// Open the page in the default browser (xdg-open).
    #[arg(long)]
    open: bool,
    /// API requests per second allowed on average (bursts of twice this; 429 beyond).
    #[arg(long, default_value_t = RATE_PER_S)]
    rate: f64,
}

/// A token bucket shared by the workers.
struct Limiter {
    /// Tokens per second.
    rate: f64,
    /// Bucket size.
    burst: f64,
    state: Mutex<(f64, Instant)>,
}

impl Limiter {
    fn new(rate: f64) -> Self {
        Limiter {
            rate,
            burst: 2.0 * rate,
            state: Mutex::new((2.0 * rate, Instant::now())),
        }
    }

    /// Take one token; false when the bucket is empty.
    fn take(&self) -> bool {
        let Ok(mut s) = self.state.lock() else {
            return true;
        };
        let now = Instant::now();
        let refill = now.duration_since(s.1).as_secs_f64() * self.rate;
        s.0 = (s.0 + refill).min(self.burst);
        s.1 = now;
        if s.0 >= 1.0 {
            s.0 -= 1.0;
            true
        } else {
            false
        }
    }
}

impl ExploreCmd {
    /// Run until Ctrl-C.
    pub fn run(&self, args: &DeckArgs) -> Result<(), CliError> {
        if args.deck.is_some() || args.preset.is_some() || !args.set.is_empty() {
            return Err(CliError::Usage(
                "explore: --deck, --preset and --set do not apply; the page sets the deck (or put it in the URL)".into(),
            ));
        }
        if !(self.rate.is_finite() && self.rate >= 1.0) {
            return Err(CliError::Usage(format!(
                "--rate {} must be a finite number ≥ 1 (requests per second)",
                self.rate
            )));
        }
        let ip: IpAddr = self.host.parse().map_err(|_| {
            CliError::Usage(format!(
                "--host {}: not an IP address (e.g. 127.0.0.1, ::1, 0.0.0.0)",
                self.host.chars().take(60).collect::<String>()
            ))
        })?;
        if !ip.is_loopback() {
            errln!(
                "warning: --host {ip}: the server is reachable from the network, without authentication"
            );
        }
        let server = Server::http((ip, self.port)).map_err(|e| {
            CliError::Usage(format!("cannot listen on {ip} port {}: {e}", self.port))
        })?;
        let server = Arc::new(server);
        let addr = server
            .server_addr()
            .to_ip()
            .map(|a| a.to_string())
            .unwrap_or_else(|| format!("{ip}:{}", self.port));
        let url = format!("http://{addr}/");
        outln!("wheelrail explore: {url} (Ctrl-C to stop)")?;
        crate::output::flush_stdout()?;
        let stop = Arc::new(AtomicBool::new(false));
        {
            let (stop, server) = (stop.clone(), server.clone());
            if let Err(e) = ctrlc::set_handler(move || {
                stop.store(true, Ordering::SeqCst);
                for _ in 0..WORKERS {
                    server.unblock();
                }
            }) {
                errln!("warning: cannot catch Ctrl-C ({e}); stop the server with a signal");
            }
        }
        if self.open {
            if let Err(e) = std::process::Command::new("xdg-open").arg(&url).spawn() {
                errln!("warning: cannot open a browser ({e}); open {url}");
            }
        }
        let limiter = Arc::new(Limiter::new(self.rate));
        let workers: Vec<_> = (0..WORKERS)
            .map(|_| {
                let (server, stop, limiter) = (server.clone(), stop.clone(), limiter.clone());
                std::thread::spawn(move || {
                    while !stop.load(Ordering::SeqCst) {
                        match server.recv() {
                            Ok(rq) => serve(rq, &limiter),
                            Err(_) => break,
                        }
                    }
                })
            })
            .collect();
        for w in workers {
            let _ = w.join();
        }
        outln!("wheelrail explore: stopped")?;
        Ok(())
    }
}

fn header(name: &str, value: &str) -> Option<Header> {
    Header::from_bytes(name.as_bytes(), value.as_bytes()).ok()
}

fn respond(rq: tiny_http::Request, status: u16, content_type: &str, body: Vec<u8>) {
    let mut r = Response::from_data(body).with_status_code(status);
    for h in [
        header("Content-Type", content_type),
        header("Cache-Control", "no-store"),
        header("X-Content-Type-Options", "nosniff"),
    ]
    .into_iter()
    .flatten()
    {
        r.add_header(h);
    }
    // the client may have gone away: nothing to report to
    let _ = rq.respond(r);
}

fn error_body(message: &str) -> Vec<u8> {
    serde_json::json!({ "error": message })
        .to_string()
        .into_bytes()
}

const JSON: &str = "application/json; charset=utf-8";

/// Non-ASCII characters as \u escapes (HTTP header values are ASCII).
fn ascii(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_ascii() && !c.is_ascii_control() {
                c.to_string()
            } else {
                format!("\\u{:04x}", c as u32)
            }
        })
        .collect()
}

fn serve(mut rq: tiny_http::Request, limiter: &Limiter) {
    let url = rq.url().to_string();
    let path = url.split(['?', '#']).next().unwrap_or("").to_string();
    let method = rq.method().clone();
    if let Some(cmd) = path.strip_prefix("/api/") {
        if cmd == "schema" && method == Method::Get {
            let body = wheelrail_io::outputs::schema_json().to_string();
            return respond(rq, 200, JSON, body.into_bytes());
        }
        if method != Method::Post {
            return respond(rq, 405, JSON, error_body("use POST for /api/<command>"));
        }
        if !limiter.take() {
            return respond(
                rq,
                429,
                JSON,
                error_body(&format!(
                    "too many requests: at most {} per second (bursts of {}); try again shortly",
                    limiter.rate, limiter.burst
                )),
            );
        }
        if rq.body_length().is_some_and(|n| n > MAX_BODY_BYTES) {
            return respond(
                rq,
                413,
                JSON,
                error_body(&format!(
                    "request body too large: at most {MAX_BODY_BYTES} bytes"
                )),
            );
        }
        let mut body = Vec::new();
        let read = rq
            .as_reader()
            .take(MAX_BODY_BYTES as u64 + 1)
            .read_to_end(&mut body);
        if read.is_err() {
            return respond(rq, 400, JSON, error_body("cannot read the request body"));
        }
        if body.len() > MAX_BODY_BYTES {
            return respond(
                rq,
                413,
                JSON,
                error_body(&format!(
                    "request body too large: at most {MAX_BODY_BYTES} bytes"
                )),
            );
        }
        let cmd = cmd.to_string();
        let started = Instant::now();
        let answer = std::panic::catch_unwind(|| api::handle(&cmd, &body));
        // the server's own time (parse, compute, encode), for the page's timings
        let timing = format!("app;dur={:.2}", started.elapsed().as_secs_f64() * 1e3);
        match answer {
            Ok(Ok(a)) => {
                let content_type = a.body.content_type();
                let mut r = Response::from_data(a.body.into_bytes()).with_status_code(200);
                for h in [
                    header("Content-Type", content_type),
                    header("Cache-Control", "no-store"),
                    header("Server-Timing", &timing),
                ]
                .into_iter()
                .flatten()
                {
                    r.add_header(h);
                }
                if !a.warnings.is_empty() {
                    if let Some(h) = header("X-Wheelrail-Warnings", &ascii(&a.warnings.join(" | ")))
                    {
                        r.add_header(h);
                    }
                }
                let _ = rq.respond(r);
            }
            Ok(Err(f)) => respond(rq, f.status, JSON, error_body(&f.message)),
            Err(_) => respond(rq, 500, JSON, error_body("internal error")),
        }
        return;
    }
    if method != Method::Get && method != Method::Head {
        return respond(rq, 405, JSON, error_body("only GET for pages and assets"));
    }
    let name = if path == "/" || path == "/index.html" {
        "index.html"
    } else {
        path.strip_prefix("/assets/").unwrap_or_default()
    };
    match assets::get(name) {
        Some((ct, bytes)) => respond(rq, 200, ct, bytes.to_vec()),
        None => respond(rq, 404, "text/plain; charset=utf-8", b"not found".to_vec()),
    }
}
