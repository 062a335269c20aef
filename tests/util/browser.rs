//! A real headless Chromium driven over the W3C WebDriver protocol by `chromedriver` (Debian's
//! `chromium` and `chromium-driver`; `scripts/test` installs them when missing). The client is the
//! few WebDriver calls the browser tests need, over reqwest: no mock, no third-party driver.
//!
//! Every [`Browser`] gets its own chromedriver on a free port and a fresh profile folder, and
//! saves screenshots under `target/browser-screenshots/` (the test artefacts).
//!
//! Every page a test opens ([`Browser::goto`] or a click, at 1366 and at 360 px) and every
//! page state it photographs ([`Browser::screenshot`], at the window's width) is checked with axe-core, which
//! `scripts/test` fetches from the npm registry (`AXE_CORE_JS` names the file): a violation of
//! serious or critical impact fails the test, naming the rule and the elements.

use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::{Value, json};

/// The WebDriver id of an element.
const ELEMENT_KEY: &str = "element-6066-11e4-a52e-4f735466cecf";

/// A headless Chromium session.
pub struct Browser {
    http: reqwest::Client,
    session: String,
    driver: Child,
    _profile: tempfile::TempDir,
    /// Where [`Browser::screenshot`] writes.
    shots: PathBuf,
    /// DevTools sessions with service workers kept offline by [`Browser::set_offline`].
    offline_workers: std::sync::Mutex<Vec<String>>,
    /// The window's size, as [`Browser::set_window`] last set it.
    window: std::sync::Mutex<(u32, u32)>,
    /// The pages checked with axe-core already: width, URL and a print of the markup.
    checked: std::sync::Mutex<std::collections::HashSet<String>>,
}

/// The widths every page opened is checked at: a laptop and a phone.
const CHECKED_WIDTHS: [u32; 2] = [1366, 360];

/// axe-core's source, read once per test process from `AXE_CORE_JS`.
fn axe_source() -> &'static str {
    static SOURCE: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    SOURCE.get_or_init(|| {
        let path = std::env::var("AXE_CORE_JS").unwrap_or_else(|_| {
            concat!(env!("CARGO_MANIFEST_DIR"), "/target/axe-core-4.14.1/axe.min.js").to_owned()
        });
        std::fs::read_to_string(&path).unwrap_or_else(|e| {
            panic!("axe-core is missing at {path} ({e}): run the suite with scripts/test, which fetches it from the npm registry")
        })
    })
}

/// A print of the page's markup: its length and a 32-bit FNV-1a hash of it.
const MARKUP_PRINT: &str = r#"
const html = document.documentElement.outerHTML;
let hash = 0x811c9dc5;
for (let i = 0; i < html.length; i += 1) { hash = Math.imul(hash ^ html.charCodeAt(i), 0x01000193); }
return `${html.length}:${hash >>> 0}`;
"#;

/// Runs axe-core on the page and answers its serious and critical violations, one line each.
const AXE_RUN: &str = r#"
const done = arguments[arguments.length - 1];
axe.run(document, { resultTypes: ['violations'] }).then((results) => {
  done(results.violations
    .filter((v) => v.impact === 'serious' || v.impact === 'critical')
    .map((v) => `${v.impact} ${v.id} (${v.help}): ` + v.nodes.slice(0, 5)
      .map((n) => `${n.target.join(' ')} ${n.html.slice(0, 120)}`).join('; ')));
}).catch((error) => done([`axe-core failed: ${error}`]));
"#;

/// An element found on the page.
#[derive(Clone, Debug)]
pub struct Element(String);

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|listener| listener.local_addr())
        .expect("a free port")
        .port()
}

fn find_program(candidates: &[&str]) -> Option<PathBuf> {
    candidates
        .iter()
        .map(PathBuf::from)
        .find(|path| path.exists())
}

impl Browser {
    /// Starts chromedriver and a headless Chromium whose window is `width`×`height` px.
    /// Panics with what to install when Chromium or chromedriver is missing: a browser test
    /// is never skipped.
    pub async fn start(width: u32, height: u32) -> Browser {
        let driver_path = find_program(&[
            "/usr/bin/chromedriver",
            "/usr/lib/chromium/chromedriver",
        ])
        .expect(
            "chromedriver is missing: apt-get install chromium chromium-driver (scripts/test does)",
        );
        let chromium = find_program(&["/usr/bin/chromium", "/usr/lib/chromium/chromium"]).expect(
            "chromium is missing: apt-get install chromium chromium-driver (scripts/test does)",
        );
        let port = free_port();
        // In a process group of its own, with the Chromium it starts: dropping the browser
        // ends the whole group, so no Chromium outlives its test.
        let driver = Command::new(driver_path)
            .process_group(0)
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("start chromedriver");
        let profile = tempfile::tempdir().expect("profile folder");
        let http = reqwest::Client::builder()
            .timeout(Duration::from_secs(60))
            .build()
            .expect("HTTP client");
        let base = format!("http://127.0.0.1:{port}");
        let deadline = Instant::now() + Duration::from_secs(20);
        while http.get(format!("{base}/status")).send().await.is_err() {
            assert!(
                Instant::now() < deadline,
                "chromedriver did not start on port {port}"
            );
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
        let args = [
            "--headless".to_owned(),
            "--no-sandbox".to_owned(),
            "--disable-gpu".to_owned(),
            "--disable-dev-shm-usage".to_owned(),
            "--disable-quic".to_owned(),
            "--no-first-run".to_owned(),
            "--disable-background-networking".to_owned(),
            "--disable-component-update".to_owned(),
            "--disable-sync".to_owned(),
            format!("--window-size={width},{height}"),
            format!("--user-data-dir={}", profile.path().display()),
        ];
        let capabilities = json!({
            "capabilities": { "alwaysMatch": {
                "browserName": "chrome",
                "goog:chromeOptions": { "binary": chromium, "args": args },
            }}
        });
        let created: Value = http
            .post(format!("{base}/session"))
            .json(&capabilities)
            .send()
            .await
            .expect("new WebDriver session")
            .json()
            .await
            .expect("session JSON");
        let session = created["value"]["sessionId"]
            .as_str()
            .unwrap_or_else(|| panic!("no WebDriver session: {created}"))
            .to_owned();
        let shots = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/browser-screenshots");
        std::fs::create_dir_all(&shots).expect("screenshot folder");
        let browser = Browser {
            http,
            session: format!("{base}/session/{session}"),
            driver,
            _profile: profile,
            shots,
            offline_workers: std::sync::Mutex::default(),
            window: std::sync::Mutex::new((width, height)),
            checked: std::sync::Mutex::default(),
        };
        // Headless windows ignore --window-size for the viewport on some versions.
        browser
            .call(
                "POST",
                "/window/rect",
                json!({"width": width, "height": height}),
            )
            .await;
        browser
    }

    async fn call(&self, method: &str, path: &str, body: Value) -> Value {
        self.try_call(method, path, body)
            .await
            .unwrap_or_else(|error| panic!("WebDriver {method} {path} failed: {error}"))
    }

    /// A WebDriver command's value, or its error as `ERROR: MESSAGE`.
    async fn try_call(&self, method: &str, path: &str, body: Value) -> Result<Value, String> {
        let url = format!("{}{path}", self.session);
        let request = match method {
            "GET" => self.http.get(&url),
            "DELETE" => self.http.delete(&url),
            _ => self.http.post(&url).json(&body),
        };
        let answer: Value = request
            .send()
            .await
            .unwrap_or_else(|e| panic!("WebDriver {method} {path}: {e}"))
            .json()
            .await
            .expect("WebDriver JSON");
        if let Some(error) = answer["value"]["error"].as_str() {
            return Err(format!("{error}: {}", answer["value"]["message"]));
        }
        Ok(answer["value"].clone())
    }

    /// Opens `url` and waits for it to load; the first time, checks it with axe-core at each
    /// of [`CHECKED_WIDTHS`] and leaves the window as it was.
    pub async fn goto(&self, url: &str) {
        self.call("POST", "/url", json!({ "url": url })).await;
        self.check_new_page().await;
    }

    /// Checks the page shown with axe-core at each of [`CHECKED_WIDTHS`] and leaves the
    /// window as it was.
    async fn check_new_page(&self) {
        self.wait_for("document.readyState === 'complete'", 30)
            .await;
        let (width, height) = *self.window.lock().expect("window");
        for checked in CHECKED_WIDTHS {
            self.set_window(checked, height).await;
            self.assert_accessible().await;
        }
        self.set_window(width, height).await;
    }

    /// Fails on any violation of serious or critical impact that axe-core finds on the page
    /// now, at the window's width, naming the rule and the elements.
    pub async fn assert_accessible(&self) {
        // A page as it was checked already at this width (the same markup; a test's look at
        // the page it just opened, say) is not checked again.
        let width = self.window.lock().expect("window").0;
        let markup = self.script(MARKUP_PRINT).await;
        let seen = format!("{width} {} {markup}", self.url().await);
        if !self.checked.lock().expect("checked").insert(seen) {
            return;
        }
        let violations = self.accessibility_violations().await;
        assert!(
            violations.is_empty(),
            "axe-core on {} at {width} px: {violations:#?}",
            self.url().await
        );
    }

    /// The violations of serious or critical impact that axe-core finds on the page now, one
    /// line each: impact, rule, what it asks, and the elements.
    pub async fn accessibility_violations(&self) -> Vec<String> {
        // axe-core is sent once per document: a page checked at two widths, or photographed
        // again, already has it.
        if self.script("return typeof window.axe === 'object';").await != Value::Bool(true) {
            self.script(&format!("{}\nreturn null;", axe_source()))
                .await;
        }
        let violations = self
            .call(
                "POST",
                "/execute/async",
                json!({ "script": AXE_RUN, "args": [] }),
            )
            .await;
        violations
            .as_array()
            .into_iter()
            .flatten()
            .filter_map(|v| v.as_str().map(str::to_owned))
            .collect()
    }

    /// The current URL.
    pub async fn url(&self) -> String {
        self.call("GET", "/url", Value::Null)
            .await
            .as_str()
            .unwrap_or_default()
            .to_owned()
    }

    /// The first element matching the CSS `selector`, waiting up to 10 s for it to appear.
    pub async fn find(&self, selector: &str) -> Element {
        let deadline = Instant::now() + Duration::from_secs(10);
        loop {
            let found = self.find_all(selector).await;
            if let Some(element) = found.into_iter().next() {
                return element;
            }
            assert!(
                Instant::now() < deadline,
                "no element matches {selector} on {}",
                self.url().await
            );
            tokio::time::sleep(Duration::from_millis(100)).await;
        }
    }

    /// Every element matching the CSS `selector` now.
    pub async fn find_all(&self, selector: &str) -> Vec<Element> {
        let found = self
            .call(
                "POST",
                "/elements",
                json!({ "using": "css selector", "value": selector }),
            )
            .await;
        found
            .as_array()
            .map(|elements| {
                elements
                    .iter()
                    .filter_map(|e| e[ELEMENT_KEY].as_str())
                    .map(|id| Element(id.to_owned()))
                    .collect()
            })
            .unwrap_or_default()
    }

    /// The visible text of the first element matching `selector`, found again when the page
    /// was replaced between finding it and reading it (a form's answer arriving).
    pub async fn text(&self, selector: &str) -> String {
        let deadline = Instant::now() + Duration::from_secs(10);
        loop {
            let element = self.find(selector).await;
            let path = format!("/element/{}/text", element.0);
            match self.try_call("GET", &path, Value::Null).await {
                Ok(text) => return text.as_str().unwrap_or_default().to_owned(),
                Err(error) if error.starts_with("stale element") && Instant::now() < deadline => {
                    tokio::time::sleep(Duration::from_millis(100)).await;
                }
                Err(error) => panic!("WebDriver text of {selector} failed: {error}"),
            }
        }
    }

    /// The visible text of `element`.
    pub async fn text_of(&self, element: &Element) -> String {
        self.call("GET", &format!("/element/{}/text", element.0), Value::Null)
            .await
            .as_str()
            .unwrap_or_default()
            .to_owned()
    }

    /// Clicks the first element matching `selector`.
    pub async fn click(&self, selector: &str) {
        let element = self.find(selector).await;
        self.click_element(&element).await;
    }

    /// Clicks `element`; a page it opens is checked as [`Browser::goto`] checks one.
    pub async fn click_element(&self, element: &Element) {
        let before = self.url().await;
        self.call("POST", &format!("/element/{}/click", element.0), json!({}))
            .await;
        if self.url().await != before {
            self.check_new_page().await;
        }
    }

    /// The value of `element`'s attribute `name` ("" when it has none).
    pub async fn attribute(&self, element: &Element, name: &str) -> String {
        self.call(
            "GET",
            &format!("/element/{}/attribute/{name}", element.0),
            Value::Null,
        )
        .await
        .as_str()
        .unwrap_or_default()
        .to_owned()
    }

    /// Resizes the window to `width`×`height` px (a phone, say).
    pub async fn set_window(&self, width: u32, height: u32) {
        *self.window.lock().expect("window") = (width, height);
        self.call(
            "POST",
            "/window/rect",
            json!({"width": width, "height": height}),
        )
        .await;
    }

    /// Clears the field matching `selector` and types `text` into it.
    pub async fn fill(&self, selector: &str, text: &str) {
        let element = self.find(selector).await;
        self.call("POST", &format!("/element/{}/clear", element.0), json!({}))
            .await;
        self.call(
            "POST",
            &format!("/element/{}/value", element.0),
            json!({ "text": text }),
        )
        .await;
    }

    /// Runs `script` in the page and returns its value.
    pub async fn script(&self, script: &str) -> Value {
        self.call(
            "POST",
            "/execute/sync",
            json!({ "script": script, "args": [] }),
        )
        .await
    }

    /// Waits up to `seconds` for the page to be controlled by its service worker. The page's
    /// script registers the worker and the worker claims the page once active; where the
    /// claim is missed (a loaded machine) a navigation after activation is controlled, so the
    /// page is opened again, as a person would, once the registration is active or has been
    /// missing for a while. The failure names the registration's last state.
    pub async fn wait_for_service_worker(&self, seconds: u64) {
        const STATE: &str = "if (navigator.serviceWorker.controller) { return 'controlled'; }
            navigator.serviceWorker.getRegistration().then(function (r) {
              window.swState = !r ? 'not registered' : r.active ? 'active'
                : r.installing ? 'installing' : r.waiting ? 'waiting' : 'empty';
            }, function (e) { window.swState = 'error: ' + e; });
            return window.swState || 'unknown';";
        let deadline = Instant::now() + Duration::from_secs(seconds);
        let mut reopened = Instant::now();
        loop {
            let state = self.script(STATE).await;
            if state == "controlled" {
                return;
            }
            assert!(
                Instant::now() < deadline,
                "waited {seconds} s for a service worker to control {} (registration: {state})",
                self.url().await
            );
            let waited = reopened.elapsed();
            if (state == "active" && waited > Duration::from_secs(1))
                || waited > Duration::from_secs(10)
            {
                let url = self.url().await;
                self.call("POST", "/url", json!({ "url": url })).await;
                self.wait_for("document.readyState === 'complete'", 30)
                    .await;
                reopened = Instant::now();
            }
            tokio::time::sleep(Duration::from_millis(200)).await;
        }
    }

    /// Waits up to `seconds` for `condition` (a JavaScript expression) to be true.
    pub async fn wait_for(&self, condition: &str, seconds: u64) {
        let deadline = Instant::now() + Duration::from_secs(seconds);
        while self.script(&format!("return !!({condition});")).await != Value::Bool(true) {
            assert!(
                Instant::now() < deadline,
                "waited {seconds} s for `{condition}` on {}",
                self.url().await
            );
            tokio::time::sleep(Duration::from_millis(200)).await;
        }
    }

    /// Runs the DevTools command `cmd` with `params` through chromedriver (`goog/cdp/execute`).
    pub async fn cdp(&self, cmd: &str, params: Value) -> Value {
        self.call(
            "POST",
            "/goog/cdp/execute",
            json!({ "cmd": cmd, "params": params }),
        )
        .await
    }

    /// Switches Chromium's network off (or on again) as DevTools' "Offline" does: for the
    /// page and for each service worker (a worker is a target of its own, whose fetches the
    /// page's emulation does not reach; it is told through `Target.sendMessageToTarget`).
    pub async fn set_offline(&self, offline: bool) {
        let conditions = json!({
            "offline": offline,
            "latency": 0,
            "downloadThroughput": -1,
            "uploadThroughput": -1,
        });
        self.cdp("Network.enable", json!({})).await;
        self.cdp("Network.emulateNetworkConditions", conditions.clone())
            .await;
        if !offline {
            // Back online: the workers' sessions lift their emulation as they are left.
            let sessions = std::mem::take(&mut *self.offline_workers.lock().expect("sessions"));
            for session in sessions {
                self.cdp("Target.detachFromTarget", json!({ "sessionId": session }))
                    .await;
            }
            return;
        }
        let targets = self.cdp("Target.getTargets", json!({})).await;
        let workers: Vec<String> = targets["targetInfos"]
            .as_array()
            .into_iter()
            .flatten()
            .filter(|t| t["type"] == "service_worker")
            .filter_map(|t| t["targetId"].as_str().map(str::to_owned))
            .collect();
        for target in workers {
            let attached = self
                .cdp(
                    "Target.attachToTarget",
                    json!({ "targetId": target, "flatten": false }),
                )
                .await;
            let session = attached["sessionId"]
                .as_str()
                .unwrap_or_default()
                .to_owned();
            for (id, method, params) in [
                (1, "Network.enable", json!({})),
                (2, "Network.emulateNetworkConditions", conditions.clone()),
            ] {
                let message = json!({ "id": id, "method": method, "params": params });
                self.cdp(
                    "Target.sendMessageToTarget",
                    json!({ "sessionId": session, "message": message.to_string() }),
                )
                .await;
            }
            self.offline_workers.lock().expect("sessions").push(session);
        }
    }

    /// How the page's layout goes wrong, one line per problem (empty when it is right): an
    /// input outside its table cell or its column's heading, or outside the window; the page
    /// scrolling sideways. Inputs hidden (by `hidden`, `display: none`, `type=hidden`) are
    /// not looked at; a column heading that is not shown (a phone's stacked table) is not a
    /// bound.
    pub async fn layout_problems(&self) -> Vec<String> {
        let found = self.script(LAYOUT_CHECK).await;
        found
            .as_array()
            .map(|problems| {
                problems
                    .iter()
                    .filter_map(|p| p.as_str().map(str::to_owned))
                    .collect()
            })
            .unwrap_or_default()
    }

    /// Prints the page as Chromium would on A4 paper (with the page's print CSS) and returns
    /// the PDF's bytes; [`pdf_page_count`] counts its pages.
    pub async fn print_a4(&self) -> Vec<u8> {
        use base64::Engine;
        let pdf = self
            .call(
                "POST",
                "/print",
                json!({ "page": { "width": 21.0, "height": 29.7 }, "background": true }),
            )
            .await;
        base64::engine::general_purpose::STANDARD
            .decode(pdf.as_str().expect("PDF data"))
            .expect("PDF base64")
    }

    /// Saves a PNG of the window as `target/browser-screenshots/NAME.png` and returns its path,
    /// then checks the page as shown with axe-core.
    pub async fn screenshot(&self, name: &str) -> PathBuf {
        use base64::Engine;
        let data = self.call("GET", "/screenshot", Value::Null).await;
        let bytes = base64::engine::general_purpose::STANDARD
            .decode(data.as_str().expect("screenshot data"))
            .expect("screenshot base64");
        let path = self.shots.join(format!("{name}.png"));
        std::fs::write(&path, bytes).expect("write screenshot");
        self.assert_accessible().await;
        path
    }
}

impl Drop for Browser {
    fn drop(&mut self) {
        // Killing chromedriver alone leaves its Chromium running (hundreds of them after a
        // few runs of the suite): end its whole process group, then reap the driver.
        let _ = Command::new("kill")
            .args(["-KILL", "--", &format!("-{}", self.driver.id())])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status();
        let _ = self.driver.kill();
        let _ = self.driver.wait();
    }
}

/// The script of [`Browser::layout_problems`]: every shown input against its `td`/`th`, its
/// column's heading (the `thead` cell over the same column, colspans counted) and the window,
/// to within a pixel; then the page's width against the window's.
const LAYOUT_CHECK: &str = r#"
const problems = [];
const slack = 1;
const name = (el) => el.id || el.name || el.getAttribute('aria-label') || el.outerHTML.slice(0, 80);
const outside = (inner, outer) => inner.left < outer.left - slack || inner.right > outer.right + slack;
const columnStart = (cell) => {
  let x = 0;
  for (const c of cell.parentElement.cells) { if (c === cell) { return x; } x += c.colSpan; }
  return x;
};
const headingOver = (cell) => {
  const table = cell.closest('table');
  const head = table && table.tHead && table.tHead.rows[0];
  if (!head || cell.closest('thead')) { return null; }
  const start = columnStart(cell);
  let x = 0;
  for (const h of head.cells) {
    if (start >= x && start < x + h.colSpan) { return h; }
    x += h.colSpan;
  }
  return null;
};
for (const input of document.querySelectorAll('input, select, textarea, button')) {
  if (input.type === 'hidden' || input.closest('[hidden]')) { continue; }
  const box = input.getBoundingClientRect();
  if (box.width === 0 && box.height === 0) { continue; }
  const cell = input.closest('td, th');
  if (cell) {
    const cellBox = cell.getBoundingClientRect();
    if (outside(box, cellBox)) {
      problems.push(`${name(input)} [${box.left}, ${box.right}] is outside its cell [${cellBox.left}, ${cellBox.right}]`);
    }
    const heading = headingOver(cell);
    if (heading) {
      const headBox = heading.getBoundingClientRect();
      if (headBox.width > 0 && outside(box, headBox)) {
        problems.push(`${name(input)} [${box.left}, ${box.right}] is outside its column "${heading.innerText.trim()}" [${headBox.left}, ${headBox.right}]`);
      }
    }
  }
  if (!input.closest('.scroll, .table-scroll') && (box.left < -slack || box.right > window.innerWidth + slack)) {
    problems.push(`${name(input)} [${box.left}, ${box.right}] is outside the window (${window.innerWidth} px)`);
  }
}
// The page itself never scrolls sideways (a wide table scrolls in its own box): name the widest
// element that sticks out, so the report says what to fix.
const viewport = document.documentElement.clientWidth;
if (document.documentElement.scrollWidth > viewport + slack) {
  let widest = null;
  for (const el of document.body.querySelectorAll('*')) {
    if (el.parentElement && el.parentElement.closest('.scroll, .table-scroll')) { continue; }
    const box = el.getBoundingClientRect();
    if (box.right > viewport + slack && (!widest || box.right > widest.box.right)) { widest = { el, box }; }
  }
  problems.push(`the page is ${document.documentElement.scrollWidth} px wide in a ${viewport} px viewport` + (widest ? `: ${name(widest.el)} reaches ${widest.box.right}` : ''));
}
// A word broken over lines inside a table cell (a squeezed column under `overflow-wrap:
// anywhere` sets its letters one under another): more line boxes than the text has words.
for (const cell of document.querySelectorAll('td, th')) {
  if (cell.closest('[hidden]')) { continue; }
  const walker = document.createTreeWalker(cell, NodeFilter.SHOW_TEXT);
  for (let node = walker.nextNode(); node; node = walker.nextNode()) {
    const words = node.textContent.trim().split(/[\s\-–—]+/).filter(Boolean);
    if (words.length === 0) { continue; }
    const range = document.createRange();
    range.selectNodeContents(node);
    const lines = new Set([...range.getClientRects()].filter(r => r.width > 0).map(r => Math.round(r.top)));
    if (lines.size > words.length) {
      problems.push(`"${node.textContent.trim().slice(0, 40)}" is broken over ${lines.size} lines in its cell`);
    }
  }
}
const wide = document.scrollingElement.scrollWidth;
if (wide > window.innerWidth) {
  problems.push(`the page scrolls sideways: ${wide} px in a ${window.innerWidth} px window`);
}
return problems;
"#;

/// The number of pages of a PDF Chromium printed (its `/Type /Page` objects).
pub fn pdf_page_count(pdf: &[u8]) -> usize {
    let needle = b"/Type /Page";
    pdf.windows(needle.len() + 1)
        .filter(|w| &w[..needle.len()] == needle && w[needle.len()] != b's')
        .count()
}
