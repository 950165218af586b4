#!/usr/bin/env python3
"""lcm_wire_layouts.py - the wire-check layouts (io/wire_check.h) of every LCM type, from the
.lcm files themselves, at build time.

    lcm_wire_layouts.py OUT.h OUT.c FILE.lcm...

For each `struct X` of package epi it writes `const char *const epi_wire_layout_Y`, Y being
X without its `_t` (state_t -> epi_wire_layout_state, state_v1_t -> ..._state_v1), and one
table `epi_wire_types[]` of every type: its name, layout, and lcm-gen's fingerprint, encode,
decode, size and cleanup functions (the generic test in tests/test_wire_check.c walks it).
A changed or new .lcm file changes the layouts with no hand edit (CMake reruns this when
any of them changes).

The layout syntax is io/wire_check.h's: one token per field in order, the type
(i8 i16 i32 i64 f32 f64 bool str), ":name" when another field's array length names it,
and one "[dim]" per array dimension, a field name or a number.  Only what the wire check
can walk is accepted: primitive fields.  A nested type, or anything this small parser does
not understand, is an error naming FILE:LINE, and the build stops.
"""
import re
import sys

PRIMITIVE = {
    "int8_t": "i8", "byte": "i8", "boolean": "bool", "int16_t": "i16", "int32_t": "i32",
    "int64_t": "i64", "float": "f32", "double": "f64", "string": "str",
}
INTEGER = {"int8_t", "int16_t", "int32_t", "int64_t", "byte"}


class LcmError(Exception):
    pass


def strip_comments(text):
    """The text with // and /* */ comments blanked, newlines kept (for line numbers)."""
    out, i, n = [], 0, len(text)
    while i < n:
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(c if c == "\n" else " " for c in text[i:j]))
            i = j
        else:
            out.append(text[i])
            i += 1
    return "".join(out)


def parse(path):
    """[(struct name, [(type, name, [dims], line)], {const: value})] of one .lcm file."""
    text = strip_comments(open(path, encoding="utf-8").read())
    structs, package = [], None
    # statements end with ';', '{' or '}': walk them with their line numbers
    pos, line = 0, 1
    cur = None
    for m in re.finditer(r"[^;{}]*[;{}]", text, re.S):
        stmt, end = m.group(0), m.group(0)[-1]
        stmt_line = line + text[m.start():m.start() + len(stmt) - len(stmt.lstrip())].count("\n")
        line += stmt.count("\n")
        body = " ".join(stmt[:-1].split())
        where = "%s:%d" % (path, stmt_line)
        if end == "{":
            mm = re.fullmatch(r"struct\s+(\w+)", body)
            if not mm or cur is not None:
                raise LcmError("%s: expected 'struct NAME {', found '%s {'" % (where, body))
            cur = (mm.group(1), [], {})
        elif end == "}":
            if body or cur is None:
                raise LcmError("%s: unexpected '%s}'" % (where, body))
            structs.append(cur)
            cur = None
        elif cur is None:
            mm = re.fullmatch(r"package\s+([\w.]+)", body)
            if mm:
                package = mm.group(1)
            elif body:
                raise LcmError("%s: expected 'package' or 'struct', found '%s'" % (where, body))
        elif body.startswith("const "):
            mm = re.fullmatch(r"const\s+(\w+)\s+(.*)", body)
            if not mm or mm.group(1) not in PRIMITIVE:
                raise LcmError("%s: cannot read the constant '%s'" % (where, body))
            for item in mm.group(2).split(","):
                kv = re.fullmatch(r"\s*(\w+)\s*=\s*(\S+)\s*", item)
                if not kv:
                    raise LcmError("%s: cannot read the constant '%s'" % (where, item))
                cur[2][kv.group(1)] = kv.group(2)
        else:
            mm = re.fullmatch(r"([\w.]+)\s+(\w+)\s*((?:\[\s*\w+\s*\]\s*)*)", body)
            if not mm:
                raise LcmError("%s: cannot read the field '%s'" % (where, body))
            typ, name = mm.group(1), mm.group(2)
            if typ not in PRIMITIVE:
                raise LcmError("%s: field '%s' has type '%s': the wire check walks primitive "
                               "fields only (%s)" % (where, name, typ, " ".join(sorted(PRIMITIVE))))
            dims = re.findall(r"\[\s*(\w+)\s*\]", mm.group(3))
            cur[1].append((typ, name, dims, stmt_line))
    if cur is not None:
        raise LcmError("%s: struct '%s' is not closed" % (path, cur[0]))
    if package != "epi":
        raise LcmError("%s: package '%s', expected 'epi'" % (path, package))
    return structs


def layout(path, fields, consts):
    """The layout string of one struct, each dimension checked as LCM would."""
    lengths, seen = set(), {}
    for typ, name, dims, line in fields:
        for d in dims:
            if not d.isdigit() and d not in consts:
                lengths.add(d)
    tokens = []
    for typ, name, dims, line in fields:
        where = "%s:%d" % (path, line)
        out = []
        for d in dims:
            if d.isdigit():
                out.append(d)
            elif d in consts:
                if not consts[d].isdigit():
                    raise LcmError("%s: dimension '%s' = %s is not a count" % (where, d, consts[d]))
                out.append(consts[d])
            elif d not in seen:
                raise LcmError("%s: array '%s' is sized by '%s', not a field before it" % (where, name, d))
            elif seen[d][2] or seen[d][0] not in INTEGER:
                raise LcmError("%s: array '%s' is sized by '%s', not an integer field" % (where, name, d))
            else:
                out.append(d)
        tok = PRIMITIVE[typ]
        if name in lengths:
            tok += ":" + name
        tok += "".join("[%s]" % d for d in out)
        tokens.append(tok)
        seen[name] = (typ, line, dims)
    return " ".join(tokens)


def main(argv):
    if len(argv) < 4:
        sys.stderr.write("usage: lcm_wire_layouts.py OUT.h OUT.c FILE.lcm...\n")
        return 2
    out_h, out_c, files = argv[1], argv[2], sorted(argv[3:])
    types = []
    try:
        for f in files:
            for name, fields, consts in parse(f):
                if not name.endswith("_t"):
                    raise LcmError("%s: struct '%s': the project's types end in _t" % (f, name))
                types.append((name, layout(f, fields, consts), f))
    except (LcmError, OSError) as e:
        sys.stderr.write("lcm_wire_layouts: %s\n" % e)
        return 1
    types.sort()
    gen = "/* generated by cmake/lcm_wire_layouts.py from %s: do not edit */\n" % " ".join(
        f.split("/lcmtypes/")[-1] for f in files)
    h = [gen, "#ifndef EPI_WIRE_LAYOUTS_H\n#define EPI_WIRE_LAYOUTS_H\n\n#include <stdint.h>\n\n"]
    for name, lay, f in types:
        h.append("extern const char *const epi_wire_layout_%s;\n" % name[:-2])
    h.append("""
/* Every type of lcmtypes/ and lcmtypes/legacy/, by name ("epi.state_t"), with lcm-gen's
 * functions, so that a test can walk them all. */
typedef struct {
  const char *name, *layout;
  int64_t (*hash)(void);
  int (*encode)(void *buf, int offset, int maxlen, const void *msg);
  int (*decode)(const void *buf, int offset, int maxlen, void *msg);
  int (*encoded_size)(const void *msg);
  int (*decode_cleanup)(void *msg);
  unsigned long size; /* sizeof the C struct */
} epi_wire_type;

extern const epi_wire_type epi_wire_types[];
extern const int epi_wire_ntypes;

#endif
""")
    c = [gen, "#include \"epi_wire_layouts.h\"\n\n"]
    for name, lay, f in types:
        c.append("#include \"epi_%s.h\"\n" % name)
    c.append("\n")
    for name, lay, f in types:
        c.append("/* %s */\nconst char *const epi_wire_layout_%s =\n    \"%s\";\n" % (
            f.split("/lcmtypes/")[-1], name[:-2], lay))
    # lcm-gen's functions take the type's own pointer: wrappers with void * (no casts of
    # function pointers, whose calls would be undefined)
    for name, lay, f in types:
        t = "epi_" + name
        c.append("\nstatic int %s_enc(void *b, int o, int n, const void *m) { return %s_encode(b, o, n, m); }\n"
                 "static int %s_dec(const void *b, int o, int n, void *m) { return %s_decode(b, o, n, m); }\n"
                 "static int %s_size(const void *m) { return %s_encoded_size(m); }\n"
                 "static int %s_clean(void *m) { return %s_decode_cleanup(m); }\n" % ((name, t) * 4))
    c.append("\nconst epi_wire_type epi_wire_types[] = {\n")
    for name, lay, f in types:
        t = "epi_" + name
        c.append("    {\"epi.%s\", epi_wire_layout_%s, __%s_get_hash, %s_enc, %s_dec, %s_size, %s_clean,\n"
                 "     sizeof(%s)},\n" % (name, name[:-2], t, name, name, name, name, t))
    c.append("};\nconst int epi_wire_ntypes = %d;\n" % len(types))
    for path, parts in ((out_h, h), (out_c, c)):
        with open(path, "w", encoding="utf-8") as g:
            g.write("".join(parts))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
