#!/bin/sh
# report.html in a real browser (issue 15): one self-contained file (no external
# reference, every figure a data: URI that decodes to the report's own PNG), drawn
# by headless Chromium: a screenshot that is not blank and shows every figure, and a
# print on A4 with every image in it. SKIP where Chromium or gnuplot is missing.
. "${RC_SRCDIR:-.}/tests/tap.sh"
rc=$RC_BIN
cd "$tmp" || exit 1

command -v gnuplot >/dev/null 2>&1 || { echo "1..0 # SKIP gnuplot not installed (Debian: gnuplot-nox)"; exit 0; }
command -v python3 >/dev/null 2>&1 || { echo "1..0 # SKIP python3 not installed"; exit 0; }

"$rc" report -o rep --speed 60 --size 400x250 --audit >/dev/null 2>err; status=$?
ok $status "report runs"; [ $status -eq 0 ] || sed 's/^/# /' err
html=rep/report.html
figures=$(grep -c '<figure id=' $html)
pngs=$(ls rep/*.png | wc -l)
[ "$figures" -eq "$pngs" ] && [ "$figures" -ge 8 ]; ok $? "every PNG of the directory is a figure of the report ($figures of $pngs)"
grep -q '<figure id="effects-map-seat.png">' $html && grep -q '<h2>Can the 32-run study be trusted?</h2>' $html
ok $? "report.html has the audit's section and the effects map"

# ---------------------------------------------------- self-contained, as text
refs=$(grep -Eio 'https?:|ftp:|file:|<script|<link|<iframe|<object|<embed|@import|url\(|href=|src="[^d][^"]*"' $html | sort -u | tr '\n' ' ')
[ -z "$refs" ]; ok $? "no external reference, script or link in report.html (found: $refs)"
[ "$(grep -o 'src="data:image/png;base64,' $html | wc -l)" -eq "$figures" ]
ok $? "every figure's src is a data: URI of a PNG"
grep -q '@page { size: A4' $html && grep -q 'page-break-inside: avoid' $html && grep -q 'max-width: 100%' $html
ok $? "print rules: A4 pages, figures never split, never wider than the page"

# Every data: URI decodes to a whole PNG (signature, chunk CRCs, inflatable image
# data, IEND), byte for byte the report's own file of that name.
py_check "every data: URI is a valid PNG, identical to the figure file" rep <<'EOF'
import base64, os, re, struct, sys, zlib
d = sys.argv[1]
page = open(os.path.join(d, "report.html"), encoding="utf-8").read()
found = re.findall(r'<figure id="([^"]*)">\s*<img alt="[^"]*" src="data:image/png;base64,([A-Za-z0-9+/=]*)">', page)
assert len(found) == page.count("<figure"), "a figure without an embedded PNG"
for name, b64 in found:
    png = base64.b64decode(b64, validate=True)
    assert png[:8] == b"\x89PNG\r\n\x1a\n", name + ": no PNG signature"
    i, idat, kinds = 8, b"", []
    while i < len(png):
        n, = struct.unpack(">I", png[i:i + 4]); kind = png[i + 4:i + 8]; body = png[i + 8:i + 8 + n]
        crc, = struct.unpack(">I", png[i + 8 + n:i + 12 + n])
        assert zlib.crc32(kind + body) & 0xffffffff == crc, name + ": bad CRC in " + kind.decode()
        kinds.append(kind); idat += body if kind == b"IDAT" else b""; i += 12 + n
    assert kinds[0] == b"IHDR" and kinds[-1] == b"IEND", name + ": chunks out of order"
    w, h = struct.unpack(">II", png[16:24])
    assert (w, h) == (400, 250), name + ": %dx%d" % (w, h)
    zlib.decompress(idat)
    assert png == open(os.path.join(d, name), "rb").read(), name + ": differs from the file"
EOF
if command -v file >/dev/null 2>&1; then
  python3 -c '
import base64, re, sys
page = open(sys.argv[1]).read()
for k, b in enumerate(re.findall(r"base64,([A-Za-z0-9+/=]*)", page)):
    open("uri%d.png" % k, "wb").write(base64.b64decode(b))' $html
  bad=$(for f in uri*.png; do file -b "$f" | grep -q '^PNG image data, 400 x 250' || echo "$f"; done)
  [ -z "$bad" ] && [ -e uri0.png ]; ok $? "file(1) reads each data: URI as a 400 x 250 PNG (bad: $bad)"
else
  skip "file(1) reads each data: URI as a PNG" "file is not installed"
fi

# --------------------------------------------------------- in the browser
chromium=$(command -v chromium || command -v chromium-browser) || {
  for d in "screenshot is not blank" "every figure is drawn, each area non-uniform" \
           "the effects map is drawn where its figure is, a heat map of reds and blues" \
           "prints on A4" "the print holds every figure"; do skip "$d" "chromium is not installed"; done
  done_testing
}
# browse FILE ARGS...: headless Chromium on FILE, with a profile of its own
browse() {
  page=$1; shift
  timeout 180 "$chromium" --headless --disable-gpu --no-sandbox --user-data-dir="$tmp/profile" \
    --no-first-run --hide-scrollbars --run-all-compositor-stages-before-draw \
    --virtual-time-budget=10000 "$@" "file://$tmp/$page" >chromium.log 2>&1
}
# The same page with every figure replaced by a white PNG of its size: it lays out
# the same, so the rows where the two screenshots differ are the figures.
python3 - $html blank.html <<'EOF'
import base64, re, struct, sys, zlib
def chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xffffffff)
rows = b"".join(b"\0" + b"\xff" * (400 * 3) for _ in range(250))
white = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 400, 250, 8, 2, 0, 0, 0))
         + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))
uri = "data:image/png;base64," + base64.b64encode(white).decode()
page = open(sys.argv[1]).read()
open(sys.argv[2], "w").write(re.sub(r"data:image/png;base64,[A-Za-z0-9+/=]*", uri, page))
EOF
cp $html page.html
# pngrows.rows_of(PATH): width, height, bytes a pixel and the unfiltered rows of an
# 8-bit RGB or RGBA PNG (what Chromium writes), for the checks below.
cat >pngrows.py <<'EOF'
import struct, sys, zlib
def rows_of(path):
    d = open(path, "rb").read()
    if d[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit("not a PNG")
    i, idat = 8, []
    while i < len(d):
        n, = struct.unpack(">I", d[i:i + 4]); t = d[i + 4:i + 8]; c = d[i + 8:i + 8 + n]; i += 12 + n
        if t == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", c[:10])
        elif t == b"IDAT":
            idat.append(c)
    raw = zlib.decompress(b"".join(idat)); bpp = {2: 3, 6: 4}[ctype]; stride = w * bpp
    prev = bytearray(stride); p = 0; out = []
    for y in range(h):
        f = raw[p]; line = bytearray(raw[p + 1:p + 1 + stride]); p += 1 + stride
        if f == 1:
            for x in range(bpp, stride): line[x] = (line[x] + line[x - bpp]) & 255
        elif f == 2:
            line = bytearray((a + b) & 255 for a, b in zip(line, prev))
        elif f == 3:
            for x in range(stride):
                line[x] = (line[x] + ((line[x - bpp] if x >= bpp else 0) + prev[x]) // 2) & 255
        elif f == 4:
            for x in range(stride):
                a = line[x - bpp] if x >= bpp else 0; b = prev[x]; c = prev[x - bpp] if x >= bpp else 0
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        out.append(bytes(line)); prev = line
    return w, h, bpp, out
# The row ranges where screenshots a and b (rows_of's rows) differ: the figures.
def figure_areas(a, b):
    areas = []
    for y, (ra, rb) in enumerate(zip(a, b)):
        if ra != rb:
            if areas and y - areas[-1][1] <= 8:
                areas[-1][1] = y
            else:
                areas.append([y, y])
    return areas
EOF
shot="--force-device-scale-factor=0.5 --window-size=760,14000"
browse page.html $shot --screenshot="$tmp/page.png"; st1=$?
browse blank.html $shot --screenshot="$tmp/blank.png"; st2=$?
[ $st1 -eq 0 ] && [ $st2 -eq 0 ] || sed 's/^/# /' chromium.log
py_check "screenshot is not blank" page.png <<'EOF'
import sys
sys.path.insert(0, ".")
from pngrows import rows_of
w, h, bpp, rows = rows_of(sys.argv[1])
inked = sum(1 for r in rows for x in range(0, len(r), bpp) if min(r[x:x + 3]) < 200)
print("inked pixels: %d of %d" % (inked, w * h))
assert inked > 0.01 * w * h, "blank"
last = max(y for y, r in enumerate(rows) if min(r) < 245)
assert last < h - 50, "the page is longer than the screenshot: %d rows" % last
EOF
py_check "every figure is drawn, each area non-uniform" page.png blank.png "$figures" <<'EOF'
import sys
sys.path.insert(0, ".")
from pngrows import rows_of, figure_areas
_, _, bpp, a = rows_of(sys.argv[1])
_, _, _, b = rows_of(sys.argv[2])
want = int(sys.argv[3])
areas = figure_areas(a, b)
print("figure areas (rows at half scale):", areas)
assert len(areas) == want, "%d figure areas, want %d" % (len(areas), want)
for top, bottom in areas:
    assert bottom - top >= 0.8 * 125, "a figure area %d rows high, want about 125" % (bottom - top)
    colours = set()
    for r in a[top:bottom + 1]:
        colours.update(r[x:x + 3] for x in range(0, len(r), bpp))
    assert len(colours) >= 16, "a uniform figure area at rows %d-%d" % (top, bottom)
EOF
# the effects map (issue 14), by its place among the figures: its area is drawn, in
# the heat map's colours (saturated reds and blues), where the blank page has white
py_check "the effects map is drawn where its figure is, a heat map of reds and blues" page.png blank.png $html <<'EOF'
import re, sys
sys.path.insert(0, ".")
from pngrows import rows_of, figure_areas
_, _, bpp, a = rows_of(sys.argv[1])
_, _, _, b = rows_of(sys.argv[2])
ids = re.findall(r'<figure id="([^"]*)">', open(sys.argv[3]).read())
k = ids.index("effects-map-seat.png")
areas = figure_areas(a, b)
top, bottom = areas[k]
px = [ra[x:x + 3] for ra, rb in zip(a[top:bottom + 1], b[top:bottom + 1])
      for x in range(0, len(ra), bpp) if ra[x:x + 3] != rb[x:x + 3]]   # the figure's own
red = sum(1 for p in px if p[0] > p[2] + 80)
blue = sum(1 for p in px if p[2] > p[0] + 40)
print("effects map: figure %d of %d, rows %d-%d, %d red and %d blue pixels" % (k + 1, len(ids), top, bottom, red, blue))
assert red > 0.03 * len(px) and blue > 0.002 * len(px), "not a heat map"   # others: red < 2 %
EOF
browse page.html --no-pdf-header-footer --print-to-pdf="$tmp/page.pdf"
# A4 is 595.28 x 841.89 pt; Chromium rounds it to its own units
py_check "prints on A4" page.pdf <<'EOF'
import re, sys
pdf = open(sys.argv[1], "rb").read()
boxes = re.findall(rb"/MediaBox \[0 0 ([0-9.]+) ([0-9.]+)\]", pdf)
assert boxes, "no page"
for w, h in boxes:
    assert abs(float(w) - 595.28) < 1 and abs(float(h) - 841.89) < 1, "page %s x %s pt" % (w, h)
print("%d A4 pages" % len(boxes))
EOF
# each figure a 400 x 250 image in the print (a broken one would be an icon)
images=$(tr '\n' ' ' <page.pdf | grep -a -o '/Subtype /Image /Width 400 /Height 250 ' | wc -l)
[ "$images" -eq "$figures" ]; ok $? "the print holds every figure ($images 400x250 images of $figures)"

done_testing
