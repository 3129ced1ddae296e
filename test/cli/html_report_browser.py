#!/usr/bin/python3
"""html_report_browser.py RUN_DIR SCREENSHOT [--expect-video] [--expect-failed]

Opens RUN_DIR/report.html in headless Chromium and checks that it works
offline: every img, video and a link names a file inside RUN_DIR; in the
browser every image decodes and every video loads its metadata; nothing on
the page throws a script error; the screenshot saved to SCREENSHOT is not
blank. Prints the page's load time (performance timing, ms). The browser is
started in a process group of its own and killed by that group's id after a
timeout, so no process outlives the test.
"""
import html.parser
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile

TIMEOUT_S = 90


class Links(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.refs = []  # (tag, attribute, value)

    def handle_starttag(self, tag, attrs):
        for name, value in attrs:
            if (tag, name) in (("img", "src"), ("video", "src"), ("source", "src"), ("a", "href"),
                               ("link", "href"), ("script", "src"), ("iframe", "src")):
                self.refs.append((tag, name, value or ""))


def fail(message):
    print("html_report_browser.py: " + message, file=sys.stderr)
    sys.exit(1)


def check_links(run_dir, page):
    parser = Links()
    parser.feed(page)
    root = os.path.realpath(run_dir)
    for tag, name, value in parser.refs:
        if tag in ("link", "script", "iframe"):
            fail("the page loads a %s (%s); it must be self-contained" % (tag, value))
        if re.match(r"^[a-z]+:", value) or value.startswith("/") or value.startswith("#"):
            fail("<%s %s=%r> is not a relative link to a file of the folder" % (tag, name, value))
        target = os.path.realpath(os.path.join(root, value))
        if not target.startswith(root + os.sep) or not os.path.isfile(target):
            fail("<%s %s=%r> names no file of %s" % (tag, name, value, run_dir))
    return parser.refs


# The harness: report.html in a frame, and a script that waits for every
# image and video of it and writes what it found into the harness's DOM
# (Chromium's --dump-dom prints it).
HARNESS = """<!DOCTYPE html><html><body><div id="result">pending</div>
<iframe id="f" src="report.html" style="width:1280px;height:900px"></iframe>
<script>
const out = document.getElementById('result');
window.addEventListener('error', e => { out.textContent = 'SCRIPT-ERROR ' + e.message; });
document.getElementById('f').addEventListener('load', () => {
  const doc = document.getElementById('f').contentDocument;
  const win = document.getElementById('f').contentWindow;
  const t = win.performance.timing;
  const imgs = [...doc.images];
  const vids = [...doc.querySelectorAll('video')];
  const badImgs = imgs.filter(i => !i.complete || i.naturalWidth === 0).map(i => i.getAttribute('src'));
  const pending = vids.map(v => new Promise(ok => {
    if (v.readyState >= 1) return ok([v.getAttribute('src'), v.videoWidth, null]);
    v.addEventListener('loadedmetadata', () => ok([v.getAttribute('src'), v.videoWidth, null]));
    v.addEventListener('error', () => ok([v.getAttribute('src'), 0, v.error ? v.error.code : -1]));
    v.load();
  }));
  Promise.all(pending).then(vs => {
    out.textContent = 'RESULT ' + JSON.stringify({
      load_ms: t.loadEventEnd - t.navigationStart, images: imgs.length, bad_images: badImgs,
      videos: vs, title: doc.title});
  });
});
</script></body></html>
"""


def run_browser(args, profile):
    """Runs chromium with `args`; returns (stdout, stderr); kills its process group on timeout."""
    cmd = ["chromium", "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-crash-reporter", "--disable-breakpad",
           "--user-data-dir=" + profile, "--enable-logging=stderr", "--v=0"] + args
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    try:
        out, err = proc.communicate(timeout=TIMEOUT_S)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        fail("chromium did not finish in %d s" % TIMEOUT_S)
    finally:
        # Whatever the browser left in its group (zygote, GPU or renderer processes).
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    return out.decode("utf-8", "replace"), err.decode("utf-8", "replace")


def not_blank(png):
    from PIL import Image
    image = Image.open(png).convert("L")
    lo, hi = image.getextrema()
    colours = image.getcolors(maxcolors=1 << 16)
    return hi - lo > 64 and (colours is None or len(colours) > 16)


def main():
    if len(sys.argv) < 3:
        fail("usage: html_report_browser.py RUN_DIR SCREENSHOT [--expect-video] [--expect-failed]")
    run_dir, screenshot = sys.argv[1], sys.argv[2]
    flags = sys.argv[3:]
    page_path = os.path.join(run_dir, "report.html")
    if not os.path.isfile(page_path):
        fail("no " + page_path)
    with open(page_path, encoding="utf-8") as f:
        page = f.read()
    refs = check_links(run_dir, page)
    if "--expect-video" in flags and not any(tag == "video" for tag, _, _ in refs):
        fail("the page shows no video")
    if "--expect-failed" in flags and 'class="trial"' not in page:
        fail("the page shows no failed trial")

    profile = tempfile.mkdtemp(prefix="spatula_chromium_")
    harness = os.path.join(run_dir, "_browser_check.html")
    try:
        with open(harness, "w", encoding="utf-8") as f:
            f.write(HARNESS)
        url = "file://" + os.path.realpath(harness)
        out, err = run_browser(["--allow-file-access-from-files", "--virtual-time-budget=10000",
                                "--dump-dom", url], profile)
        m = re.search(r"RESULT (\{.*?\})</div>", out.replace("&quot;", '"'))
        if not m:
            fail("the harness reported nothing: " + re.sub(r"\s+", " ", out)[:400])
        result = json.loads(m.group(1))
        if result["bad_images"]:
            fail("images the browser could not show: %s" % result["bad_images"])
        bad_videos = [v for v in result["videos"] if v[1] <= 0]
        if bad_videos:
            fail("videos the browser could not play (src, width, MediaError code): %s" % bad_videos)
        errors = [l for l in err.splitlines() if "Uncaught" in l or ("CONSOLE" in l and "error" in l.lower())]
        if errors:
            fail("script errors: " + " | ".join(errors[:5]))
        url = "file://" + os.path.realpath(page_path)
        _, err = run_browser(["--screenshot=" + os.path.realpath(screenshot), "--window-size=1280,2000",
                              "--hide-scrollbars", url], profile)
        if not os.path.isfile(screenshot) or not not_blank(screenshot):
            fail("the screenshot %s is missing or blank" % screenshot)
        print("html_report_browser.py: ok: %d images, %d videos; page loaded in %d ms; screenshot %s"
              % (result["images"], len(result["videos"]), result["load_ms"], screenshot))
    finally:
        os.remove(harness)
        shutil.rmtree(profile, ignore_errors=True)


if __name__ == "__main__":
    main()
