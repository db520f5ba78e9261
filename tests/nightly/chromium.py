"""Open a local HTML page in headless Chromium (Debian's ``chromium``): load errors, images
and their rendered sizes, and a screenshot."""

from __future__ import annotations

import html
import json
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run",
         "--disable-extensions", "--hide-scrollbars"]
CHECK = """<script>
window.__errors = [];
window.addEventListener('error', function (e) {
  var t = e.target || {};
  window.__errors.push(e.message || ('failed to load ' + (t.src || t.href || t.tagName)));
}, true);
window.addEventListener('load', function () {
  var imgs = Array.prototype.slice.call(document.images);
  var out = {images: imgs.length, tables: document.querySelectorAll('table').length,
             errors: window.__errors, sizes: imgs.map(function (i) {
               var r = i.getBoundingClientRect();
               return [i.alt, i.complete, i.naturalWidth, i.naturalHeight,
                       Math.round(r.width), Math.round(r.height)]; })};
  var pre = document.createElement('pre'); pre.id = '__check';
  pre.textContent = JSON.stringify(out); document.body.appendChild(pre);
});
</script>"""


def chromium() -> str | None:
    return shutil.which("chromium") or shutil.which("chromium-browser")


def _run(args: list[str], profile: str) -> subprocess.CompletedProcess:
    exe = chromium()
    assert exe is not None
    return subprocess.run([exe, *FLAGS, f"--user-data-dir={profile}", *args],
                          capture_output=True, text=True, timeout=120)


def inspect_page(page: Path, screenshot: Path) -> dict:
    """Load ``page`` (a copy with a checking script in its head), return ``{images, tables,
    errors, sizes: [alt, complete, naturalWidth, naturalHeight, width, height]}``, and save a
    full-page screenshot."""
    with tempfile.TemporaryDirectory() as tmp:
        probe = Path(page).with_name(f".probe_{Path(page).name}")
        text = Path(page).read_text()
        probe.write_text(text.replace("<head>", "<head>" + CHECK, 1))
        try:
            r = _run(["--virtual-time-budget=10000", "--dump-dom", probe.resolve().as_uri()],
                     str(Path(tmp) / "p1"))
        finally:
            probe.unlink()
        m = re.search(r'<pre id="__check">(.*?)</pre>', r.stdout, re.S)
        if m is None:
            raise AssertionError(f"chromium gave no check result for {page}: rc {r.returncode}, "
                                 f"stderr {r.stderr[-800:]}")
        res = json.loads(html.unescape(m.group(1)))
        res["console_errors"] = [ln for ln in r.stderr.splitlines()
                                 if "Uncaught" in ln or "ERR_FILE_NOT_FOUND" in ln]
        s = _run(["--window-size=1400,2600", f"--screenshot={Path(screenshot).resolve()}",
                  Path(page).resolve().as_uri()], str(Path(tmp) / "p2"))
        if not Path(screenshot).is_file():
            raise AssertionError(f"chromium wrote no screenshot of {page}: {s.stderr[-800:]}")
        return res
