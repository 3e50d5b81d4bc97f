"""Command line of demcal_plots (run from scripts/: python3 -m demcal_plots ...).

  report RUN_DIR [--out DIR] [--target FILE.yaml]
      the HTML page and Markdown twin of a run directory (report.py lists the kinds)
  fidelity CSV OUT_STEM
      the run-time-against-error chart of a fidelity-study CSV (format: figures.fidelity_chart)
  check-page INDEX.html [--dom DOM.html]
      checks a page: every <img> and local <a href> target exists, images decode; with --dom,
      the same on the DOM a browser dumped (chromium --headless --dump-dom)

Exit codes: 0 ok, 1 the check failed, 2 bad input, 4 matplotlib/h5py/yaml missing.
"""
import sys


def main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(argv) >= 2 else 2
    try:
        import h5py  # noqa: F401
        import matplotlib
        import yaml  # noqa: F401

        matplotlib.use("Agg")
    except ImportError as e:
        print(f"demcal_plots: {e}; install Debian python3-matplotlib python3-h5py python3-yaml "
              "(scripts/setup_deps.sh does)", file=sys.stderr)
        return 4
    from . import check_page, figures, readers, report

    cmd, args = argv[1], argv[2:]

    def option(name):
        if name in args:
            i = args.index(name)
            if i + 1 >= len(args):
                raise ValueError(f"{name} needs a value")
            value = args[i + 1]
            del args[i:i + 2]
            return value
        return None

    try:
        if cmd == "report":
            out, target = option("--out"), option("--target")
            if len(args) != 1:
                raise ValueError("report needs one RUN_DIR")
            for path in report.build(args[0], out, target):
                print(f"wrote {path}")
            return 0
        if cmd == "fidelity":
            if len(args) != 2:
                raise ValueError("fidelity needs CSV OUT_STEM")
            rows = readers.read_csv(args[0])
            fig = figures.fidelity_chart(rows, figures.caption(args[0], "all levels", [], "-"))
            for name in figures.save(fig, args[1]):
                print(f"wrote {name}")
            return 0
        if cmd == "check-page":
            dom = option("--dom")
            if len(args) != 1:
                raise ValueError("check-page needs INDEX.html")
            problems = check_page.check(args[0], dom)
            for p in problems:
                print(f"check-page: {p}", file=sys.stderr)
            if not problems:
                print(f"check-page: {args[0]} ok")
            return 1 if problems else 0
        raise ValueError(f"unknown command {cmd!r} (report, fidelity, check-page)")
    except (ValueError, OSError, KeyError) as e:
        print(f"demcal_plots {cmd}: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
