"""Build ``assets/vega/offline_template.html``: DVC's plots page with Vega inlined.

``dvc plots show`` writes a page that loads vega, vega-lite and vega-embed from a CDN, so it is
blank offline. ``.dvc/config`` points ``plots.html_template`` at this template instead: the
same page with the three libraries inlined (the versions DVC's renderer names, from the npm
registry; their BSD-3-Clause licences beside them in ``assets/vega/``). Rebuild it from the
packages' ``build/*.min.js``::

    npm pack vega@5.20.2 vega-lite@5.2.0 vega-embed@6.18.2   # then unpack build/*.min.js to DIR
    python scripts/build_plots_template.py DIR
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
VEGA = ROOT / "assets" / "vega"
LIBS = ("vega.min.js", "vega-lite.min.js", "vega-embed.min.js")

PAGE = """<!DOCTYPE html>
<html>
<head>
    {refresh_tag}
    <meta charset="utf-8">
    <title>DVC plots (offline)</title>
%s
    <style>
        body { font-family: sans-serif; }
        table { border-spacing: 15px; }
    </style>
</head>
<body>
    {plot_divs}
</body>
</html>
"""


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        raise SystemExit(__doc__)
    src = Path(argv[0])
    scripts = []
    for name in LIBS:
        js = (src / name).read_text(encoding="utf-8")
        for ph in ("{plot_divs}", "{scripts}", "{refresh_tag}"):  # DVC substitutes these
            if ph in js:
                raise SystemExit(f"{src / name} contains the placeholder {ph}")
        scripts.append(f"    <script>/* {name} */\n{js}\n    </script>")
    out = VEGA / "offline_template.html"
    out.write_text(PAGE % "\n".join(scripts), encoding="utf-8")
    print(f"wrote {out} ({out.stat().st_size / 1e3:.0f} kB)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
