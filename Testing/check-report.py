#!/usr/bin/env python3
"""Reads a `rapid-anatomy report` page the way a browser would need to: it parses as HTML, its
stage table has the expected rows, every embedded image is a PNG that decodes (zlib-valid IDAT).
Usage: check-report.py REPORT.html ROWS MINIMUM_IMAGES"""
import base64
import html.parser
import struct
import sys
import zlib


class Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.rows = 0
        self.in_body = False
        self.images = []
        self.svgs = 0

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "tbody":
            self.in_body = True
        elif tag == "tr" and self.in_body:
            self.rows += 1
        elif tag == "img":
            self.images.append(attrs.get("src", ""))
        elif tag == "svg":
            self.svgs += 1

    def handle_endtag(self, tag):
        if tag == "tbody":
            self.in_body = False


def png_decodes(uri):
    prefix = "data:image/png;base64,"
    if not uri.startswith(prefix):
        return False
    data = base64.b64decode(uri[len(prefix):])
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return False
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height = struct.unpack(">II", chunk[:8])
        elif kind == b"IDAT":
            idat += chunk
        pos += 12 + length
    raw = zlib.decompress(idat)
    return width > 0 and height > 0 and len(raw) >= height * (width * 3 + 1)


def main():
    path, rows, minimum_images = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    page = Page()
    page.feed(open(path, encoding="utf-8").read())
    ok = True
    if page.rows != rows:
        print("FAIL: %d table rows, expected %d" % (page.rows, rows))
        ok = False
    if len(page.images) < minimum_images or not all(png_decodes(u) for u in page.images):
        print("FAIL: %d images, not all decode" % len(page.images))
        ok = False
    if page.svgs == 0:
        print("FAIL: no angle histograms")
        ok = False
    print("%s: %d rows, %d images, %d histograms" % (path, page.rows, len(page.images), page.svgs))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
