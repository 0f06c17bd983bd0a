"""The cohort's table and page from its cases' status.json and report.json: cohort.csv, a row per
case and organ (a failed case or organ a row with its reason), and cohort.html, the same table,
sortable, with each case's thumbnail and links to its report and viewer page."""
import argparse
import csv
import html
import json
import os
import re
from pathlib import Path

STAGES = ("contours", "reconstruction", "simplification", "remeshing", "contacts", "export")
COLUMNS = (
    ["case", "organ", "label", "status", "reason"]
    + ["seconds_" + s for s in STAGES]
    + ["faces", "min_angle", "max_angle", "volume_ml", "watertight", "self_intersections",
       "components", "genus", "organs_touched", "crossing_pairs", "vertices_inside"]
)


def rows_of(status_path):
    status = json.loads(Path(status_path).read_text())
    case_dir = Path(status_path).parent
    base = {"case": status["case"]}
    report_path = case_dir / "report.json"
    if status["status"] == "failed" or not report_path.exists():
        return [dict(base, status="failed", reason=status.get("reason", ""))], status
    report = json.loads(report_path.read_text())
    touched = {}
    for c in report.get("contacts", []):
        for a, b in ((c["organ_a"], c["organ_b"]), (c["organ_b"], c["organ_a"])):
            t = touched.setdefault(a, {"organs": 0, "crossing": 0, "inside": 0})
            t["organs"] += 1
            t["crossing"] += c["after"]["crossing_pairs"]
            t["inside"] += c["after"]["vertices_inside"]
    rows = []
    for organ in report["organs"]:
        row = dict(base, organ=organ["name"], label=organ.get("label"), status=organ["status"],
                   reason=organ.get("error", ""))
        for stage in organ.get("stages", []):
            if stage.get("name") in STAGES:
                row["seconds_" + stage["name"]] = round(stage.get("seconds", 0), 3)
        for key in ("faces", "min_angle", "max_angle", "volume_ml", "watertight",
                    "self_intersections", "components", "genus"):
            value = organ.get(key)
            row[key] = round(value, 3) if isinstance(value, float) else value
        t = touched.get(organ["name"], {"organs": 0, "crossing": 0, "inside": 0})
        row.update(organs_touched=t["organs"], crossing_pairs=t["crossing"], vertices_inside=t["inside"])
        rows.append(row)
    for failure in report.get("failures", []):
        if not any(r.get("organ") == failure["organ"] for r in rows):
            rows.append(dict(base, organ=failure["organ"], label=failure.get("label"),
                             status="failed", reason=failure["error"]))
    return rows, status


def thumbnail(case_dir):
    page = case_dir / "report.html"
    if not page.exists():
        return ""
    match = re.search(r"<img alt='scene' src='(data:image/png;base64,[^']+)'", page.read_text())
    return match.group(1) if match else ""


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", required=True)
    parser.add_argument("--csv", required=True)
    parser.add_argument("--html", required=True)
    parser.add_argument("statuses", nargs="*")
    a = parser.parse_args()
    out = Path(a.out)
    all_rows, cases = [], []
    for path in a.statuses:
        rows, status = rows_of(path)
        all_rows += rows
        cases.append((status, Path(path).parent))
    temporary = a.csv + ".partial"
    with open(temporary, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        for row in all_rows:
            writer.writerow({k: row.get(k, "") for k in COLUMNS})
    os.replace(temporary, a.csv)

    cards = []
    for status, case_dir in cases:
        name = html.escape(status["case"])
        rel = os.path.relpath(case_dir, out)
        picture = thumbnail(case_dir)
        links = []
        for page, label in (("report.html", "report"), ("index.html", "viewer")):
            if (case_dir / page).exists():
                links.append("<a href='%s/%s'>%s</a>" % (html.escape(rel), page, label))
        cards.append(
            "<figure class='case %s'>%s<figcaption>%s: %s %s</figcaption></figure>" % (
                html.escape(status["status"]),
                "<img alt='%s' src='%s'>" % (name, picture) if picture else "<div class='none'>no picture</div>",
                name, html.escape(status["status"]), " ".join(links)))
    head = "".join("<th>%s</th>" % html.escape(c) for c in COLUMNS)
    body = "".join(
        "<tr class='%s'>%s</tr>" % (html.escape(str(r.get("status", ""))),
                                     "".join("<td>%s</td>" % html.escape(str(r.get(c, ""))) for c in COLUMNS))
        for r in all_rows)
    page = """<!DOCTYPE html>
<html lang='en'><head><meta charset='utf-8'><title>RapidAnatomy cohort</title>
<style>body{font-family:sans-serif;margin:2em;color:#222}table{border-collapse:collapse;font-size:.85em}
td,th{border:1px solid #bbb;padding:2px 6px}th{cursor:pointer;background:#eee}tr.failed{background:#fdd}
figure.case{display:inline-block;margin:0 1em 1em 0}figure.case img,.none{width:240px;height:180px;object-fit:contain;background:#111;color:#888}
figure.failed figcaption{color:#b00}</style></head><body>
<h1>RapidAnatomy cohort</h1><p>%d cases, %d rows (%d failed).</p><div class='cases'>%s</div>
<table id='cohort'><thead><tr>%s</tr></thead><tbody>%s</tbody></table>
<script>
document.querySelectorAll('#cohort th').forEach(function (th, column) {
  th.addEventListener('click', function () {
    var body = document.querySelector('#cohort tbody');
    var rows = Array.from(body.rows), up = th.dataset.up !== '1';
    rows.sort(function (a, b) {
      var x = a.cells[column].textContent, y = b.cells[column].textContent;
      var nx = parseFloat(x), ny = parseFloat(y);
      var c = (!isNaN(nx) && !isNaN(ny)) ? nx - ny : x.localeCompare(y);
      return up ? c : -c;
    });
    th.dataset.up = up ? '1' : '0';
    rows.forEach(function (r) { body.appendChild(r); });
  });
});
</script></body></html>
""" % (len(cases), len(all_rows), sum(r.get("status") == "failed" for r in all_rows), "".join(cards), head, body)
    temporary = a.html + ".partial"
    Path(temporary).write_text(page)
    os.replace(temporary, a.html)


if __name__ == "__main__":
    main()
