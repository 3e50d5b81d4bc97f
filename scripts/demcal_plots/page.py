"""One report page as a list of blocks, rendered twice: a self-contained HTML file and its
Markdown twin. Figures are files next to the page, linked by relative names."""
import html
import os

from .atomic import temp_name


class Page:
    def __init__(self, title):
        self.title = title
        self.blocks = []

    def heading(self, text, level=2):
        self.blocks.append(("heading", level, text))

    def para(self, text):
        self.blocks.append(("para", text))

    def code(self, text):
        self.blocks.append(("code", text))

    def table(self, header, rows, note=""):
        self.blocks.append(("table", header, [[str(c) for c in r] for r in rows], note))

    def figure(self, files, alt):
        """files: (png, svg) names relative to the page."""
        self.blocks.append(("figure", files, alt))

    def figures(self):
        return [f for b in self.blocks if b[0] == "figure" for f in b[1]]

    def html(self):
        e = html.escape
        out = ["<!DOCTYPE html>", "<html lang=\"en\"><head><meta charset=\"utf-8\">",
               f"<title>{e(self.title)}</title>",
               "<style>body{font-family:sans-serif;max-width:72em;margin:1em auto;padding:0 1em}"
               "table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #bbb;"
               "padding:.15em .5em;text-align:right}th{background:#eee}td:first-child{"
               "text-align:left}img{max-width:100%}pre{background:#f4f4f4;padding:.5em;"
               "overflow-x:auto}.note{color:#555;font-size:90%}</style></head><body>",
               f"<h1>{e(self.title)}</h1>"]
        for b in self.blocks:
            kind = b[0]
            if kind == "heading":
                out.append(f"<h{b[1]}>{e(b[2])}</h{b[1]}>")
            elif kind == "para":
                out.append(f"<p>{e(b[1])}</p>")
            elif kind == "code":
                out.append(f"<pre><code>{e(b[1])}</code></pre>")
            elif kind == "table":
                _, header, rows, note = b
                out.append("<table><tr>" + "".join(f"<th>{e(h)}</th>" for h in header) + "</tr>")
                for r in rows:
                    out.append("<tr>" + "".join(f"<td>{e(c)}</td>" for c in r) + "</tr>")
                out.append("</table>")
                if note:
                    out.append(f"<p class=\"note\">{e(note)}</p>")
            elif kind == "figure":
                png, svg = b[1]
                out.append(f"<figure><a href=\"{e(svg)}\"><img src=\"{e(png)}\" alt=\"{e(b[2])}\">"
                           f"</a><figcaption>{e(b[2])} (<a href=\"{e(svg)}\">SVG</a>)"
                           "</figcaption></figure>")
        out.append("</body></html>")
        return "\n".join(out) + "\n"

    def markdown(self):
        out = [f"# {self.title}", ""]
        for b in self.blocks:
            kind = b[0]
            if kind == "heading":
                out += ["#" * b[1] + " " + b[2], ""]
            elif kind == "para":
                out += [b[1], ""]
            elif kind == "code":
                out += ["```", b[1], "```", ""]
            elif kind == "table":
                _, header, rows, note = b
                out.append("| " + " | ".join(header) + " |")
                out.append("|" + "---|" * len(header))
                out += ["| " + " | ".join(c.replace("|", "\\|") for c in r) + " |" for r in rows]
                out.append("")
                if note:
                    out += [note, ""]
            elif kind == "figure":
                png, svg = b[1]
                out += [f"![{b[2]}]({png})", "", f"{b[2]} ([SVG]({svg}))", ""]
        return "\n".join(out)

    def write(self, out_dir):
        """Writes out_dir/index.html and out_dir/report.md, each through a temporary name."""
        paths = []
        for name, body in (("index.html", self.html()), ("report.md", self.markdown())):
            path = os.path.join(out_dir, name)
            tmp = temp_name(path)
            with open(tmp, "w") as f:
                f.write(body)
            os.replace(tmp, path)
            paths.append(path)
        return paths
