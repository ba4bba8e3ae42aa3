"""Print the live/saved parity per scene kind: foreground IoU and mean colour difference (0..255).

Runs tests/browser/parity.py's notebook in JupyterLab (headless Chromium) and
opens each saved page from file://. Usage: .venv/bin/python bench/bench_parity.py [kind ...]
"""

import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "tests" / "browser")]


def main():
    from playwright.sync_api import sync_playwright

    from browser_harness import JupyterServer, NotebookRunner
    from igltut._browser import launch
    from parity import run_parity

    with tempfile.TemporaryDirectory(prefix="igltut-parity-") as tmp, sync_playwright() as p:
        tmp = Path(tmp)
        server = JupyterServer(tmp / "jupyter")
        server.start()
        browser = launch(p)
        runner = NotebookRunner(browser, server)
        try:
            out = tmp / "pages"
            out.mkdir()
            results, run = run_parity(runner, browser, out, label="bench-parity",
                                      kinds=sys.argv[1:] or None)
            runner.close(run)
            print(f"{'scene kind':<16} {'view':>4} {'IoU':>8} {'colour diff /255':>17}")
            for kind, views in results.items():
                for k, (iou, diff) in enumerate(views):
                    print(f"{kind:<16} {k:>4} {iou:8.4f} {255 * diff:17.2f}")
        finally:
            runner.close_all()
            browser.close()
            server.stop()


if __name__ == "__main__":
    main()
