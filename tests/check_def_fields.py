#!/usr/bin/env python3
"""Check that tests/unit/test_def_fields.c has a FIELD row for every double
member (nested structs and fixed arrays included) of the public defs.

usage: check_def_fields.py <include/ihi dir> <test_def_fields.c>
"""
import pathlib
import re
import sys

DEFS = ["ihi_hull_def", "ihi_ship_def", "ihi_ice_field_def", "ihi_run_def", "ihi_captive_def"]


def struct_fields(src, name):
    m = re.search(r"typedef struct %s \{(.*?)\} %s;" % (name, name), src, re.S)
    if not m:
        sys.exit("struct %s not found in the headers" % name)
    out = []
    for line in m.group(1).split("\n"):
        line = line.split("///")[0].strip()
        mm = re.match(r"(double|ihi_\w+)\s+([^;]+);", line)
        if not mm:
            continue
        typ, names = mm.groups()
        for nm in (x.strip() for x in names.split(",")):
            if nm.startswith("*"):
                continue  # a pointer to a caller's table: not a value of the def
            arr = re.match(r"(\w+)\[(\w+)\]", nm)
            if arr and not arr.group(2).isdigit():  # a size given by a #define
                size = re.search(r"#define %s (\d+)" % arr.group(2), src)
                if not size:
                    sys.exit("array size %s of %s is not a #define in the headers" % (arr.group(2), nm))
                arr = re.match(r"(\w+)\[(\d+)\]", "%s[%s]" % (arr.group(1), size.group(1)))
            if typ == "double":
                if arr:
                    out += ["%s[%d]" % (arr.group(1), k) for k in range(int(arr.group(2)))]
                else:
                    out.append(nm)
            elif re.search(r"typedef struct %s \{" % typ, src):
                if arr:  # an array of structs: each element's fields
                    out += ["%s[%d].%s" % (arr.group(1), k, f) for k in range(int(arr.group(2)))
                            for f in struct_fields(src, typ)]
                else:
                    out += ["%s.%s" % (nm, f) for f in struct_fields(src, typ)]
    return out


def main():
    inc, test = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    src = "\n".join(p.read_text() for p in sorted(inc.glob("*.h")))
    rows = set(re.findall(r"FIELD\((\w+), ([\w.\[\]]+)\)", test.read_text()))
    missing = [(d, f) for d in DEFS for f in struct_fields(src, d) if (d, f) not in rows]
    for d, f in missing:
        print("no FIELD(%s, %s) row in %s" % (d, f, test.name))
    total = sum(len(struct_fields(src, d)) for d in DEFS)
    print("%d double fields in %d defs, %d without a row" % (total, len(DEFS), len(missing)))
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
