#!/usr/bin/env python3
"""Keep the styles' doc pages and their parsers together (issue 29).

usage: check_doc_keywords.py [--verbose] [ROOT]

For every LAMMPS style of the crushable package (the FixStyle, PairStyle, ComputeStyle and
CommandStyle macros of src/PKG-CRUSHABLE/*.h, and the styles the plugin registers), compares the
keywords its C++ parser accepts with the *keyword* items of the parsed-literal blocks in the Syntax
section of its page doc/<kind>_<name>.rst (a command's page has no kind: doc/<name>.rst; "/" in the
name becomes "_"). Fails (exit 1, one line per problem) when the parser accepts a keyword the page
does not list, or the page lists one the parser does not accept. ROOT is the repository (default:
the one this script is in). Standard library only, so that it runs before anything is built.
"""
import argparse
import re
import sys
from pathlib import Path

SRC = Path("src") / "PKG-CRUSHABLE"
DOC = Path("doc")
MACRO_KINDS = {"FixStyle": "fix", "PairStyle": "pair", "ComputeStyle": "compute", "CommandStyle": "command"}


class Style:
    """A style as LAMMPS names it (kind fix, pair, compute or command), its class, and the file it
    was found in."""

    def __init__(self, kind, name, cls, origin):
        self.kind, self.name, self.cls, self.origin = kind, name, cls, origin

    def __str__(self):
        return self.name if self.kind == "command" else f"{self.kind} {self.name}"


# ---- C++ sources ----

def strip_comments(text):
    """The text with its comments blanked (newlines kept, so that positions keep their line), so
    that commented-out parser branches and keywords quoted in comments do not count."""
    out, i, n = [], 0, len(text)
    while i < n:
        c, nxt = text[i], text[i + 1:i + 2]
        if c == "/" and nxt == "/":
            end = text.find("\n", i)
            end = n if end < 0 else end
            out.append(" " * (end - i))
            i = end
        elif c == "/" and nxt == "*":
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append(re.sub(r"[^\n]", " ", text[i:end]))
            i = end
        elif c in "\"'":
            # a string or character literal is copied whole: "//" inside one is no comment
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def line_of(text, pos):
    return text.count("\n", 0, pos) + 1


def read_source(path):
    return strip_comments(path.read_text(encoding="utf-8"))


def macro_styles(src):
    """Styles of the style macros in the headers, as a package built into LAMMPS would have them."""
    styles = []
    macro = re.compile(r"^\s*(%s)\s*\(\s*([^,\s]+)\s*,\s*(\w+)\s*\)" % "|".join(MACRO_KINDS), re.M)
    for header in sorted(src.glob("*.h")):
        for m in macro.finditer(read_source(header)):
            styles.append(Style(MACRO_KINDS[m.group(1)], m.group(2), m.group(3), header.name))
    return styles


def plugin_creators(text):
    """Creator function -> the class it makes: `Fix *tet_creator(...) { return new FixCrushableTet(`."""
    return dict(re.findall(r"(\w+)\s*\([^)]*\)\s*\{\s*return\s+new\s+(\w+)\s*\(", text))


def plugin_registrations(text):
    """(kind, name, creator) of every style lammpsplugin_init registers, through the project's
    register_style() helper or by filling a lammpsplugin_t (copied from another) and passing it to
    the registration function."""
    found = []
    for m in re.finditer(r"\bregister_style\s*\(([^;]*)\)\s*;", text):
        literals = re.findall(r'"([^"]*)"', m.group(1))
        creator = re.findall(r"&\s*(\w+)", m.group(1))
        if len(literals) >= 2 and creator:
            found.append((literals[0], literals[1], creator[-1]))
    plugins = {}
    for statement in text.split(";"):
        s = statement.strip()
        if m := re.search(r"\blammpsplugin_t\s+(\w+)\s*(?:=\s*(\w+))?$", s):
            plugins[m.group(1)] = dict(plugins.get(m.group(2), {})) if m.group(2) else {}
        elif m := re.match(r'(\w+)\.(style|name)\s*=\s*"([^"]*)"$', s):
            plugins.setdefault(m.group(1), {})[m.group(2)] = m.group(3)
        elif m := re.match(r"(\w+)\.creator\.v\d\s*=.*&\s*(\w+)$", s):
            plugins.setdefault(m.group(1), {})["creator"] = m.group(2)
        elif m := re.match(r"\(\s*\*\s*\w+\s*\)\s*\(\s*&\s*(\w+)", s):
            p = plugins.get(m.group(1), {})
            if {"style", "name", "creator"} <= p.keys():    # register_style's own body has none
                found.append((p["style"], p["name"], p["creator"]))
    return found


def plugin_styles(src):
    """Styles the plugin registers: what LAMMPS actually loads, macro or not."""
    styles = []
    for cpp in sorted(src.glob("*.cpp")):
        text = read_source(cpp)
        if "lammpsplugin_init" not in text:
            continue
        creators = plugin_creators(text)
        for kind, name, creator in plugin_registrations(text):
            styles.append(Style(kind, name, creators.get(creator, ""), cpp.name))
    return styles


def find_styles(src):
    """The package's styles, with notes on those the macros and the plugin do not agree on (not
    failures: the doc pages are what this check is about)."""
    styles = {(s.kind, s.name): s for s in macro_styles(src)}
    registered = plugin_styles(src)
    notes = []
    for p in registered:
        s = styles.get((p.kind, p.name))
        if s is None:
            notes.append(f"{p}: registered in {p.origin} without a style macro in a header")
            styles[(p.kind, p.name)] = p
        elif p.cls and p.cls != s.cls:
            notes.append(f"{p}: class {s.cls} in {s.origin}, {p.cls} in {p.origin}")
    for key, s in styles.items():
        if s.origin.endswith(".h") and not any((p.kind, p.name) == key for p in registered):
            notes.append(f"{s}: style macro in {s.origin}, not registered by the plugin")
    return sorted(styles.values(), key=lambda s: (s.kind, s.name)), notes


def style_sources(src, cls):
    """The .cpp files that define members of the style's class: a style may span several files
    (fix_crushable_tet*.cpp), and a name prefix alone would give compute crushable/fragments the
    sources of compute crushable/fragments/atom."""
    definition = re.compile(r"^(?:[\w:<>*&]+[ \t]+)*[*&]*%s::~?\w+\s*\(" % re.escape(cls), re.M)
    return [cpp for cpp in sorted(src.glob("*.cpp")) if definition.search(read_source(cpp))]


def keyword_expressions(text):
    """Regexes of the expressions that hold a keyword: arg[I] for a loop index I (a name compared
    with narg), and the variables set to exactly arg[I] (`const std::string key = arg[iarg];`).
    Values (arg[iarg + 1] and the variables holding them) are left out: "none", "binary", "warn"
    are compared against those, and they are no keywords."""
    exprs = []
    for index in sorted(set(re.findall(r"\b(\w+)\s*<\s*narg\b", text))):
        arg = r"arg\s*\[\s*%s\s*\]" % index
        exprs.append(arg)
        for var in set(re.findall(r"\b(\w+)\s*(?:=\s*%s\s*;|[({]\s*%s\s*[)}]\s*;)" % (arg, arg), text)):
            exprs.append(r"\b%s\b(?:\s*\.\s*c_str\s*\(\s*\))?" % var)
    return exprs


def comparison_patterns(expr):
    """Regexes whose group 1 is a string literal compared with expr, in the forms the parsers use:
    `key == "material"` (either side, == or !=) and `strcmp(arg[iarg], "bins") == 0` (also strncmp,
    either argument order); the look-behind keeps `b.key` and `p->key` out."""
    literal = r'"([^"]*)"'
    return [r"(?<![\w.>])%s\s*[!=]=\s*%s" % (expr, literal), r"%s\s*[!=]=\s*%s" % (literal, expr),
            r"\bstrn?cmp\s*\(\s*%s\s*,\s*%s" % (expr, literal),
            r"\bstrn?cmp\s*\(\s*%s\s*,\s*%s\s*[,)]" % (literal, expr)]


def parser_keywords(path):
    """keyword -> line of its first comparison with a keyword expression of the file."""
    text = read_source(path)
    found = {}
    for expr in keyword_expressions(text):
        for pattern in comparison_patterns(expr):
            for m in re.finditer(pattern, text):
                line = line_of(text, m.start())
                found[m.group(1)] = min(line, found.get(m.group(1), line))
    return found


def style_keywords(root, sources):
    """keyword -> "file:line" over all the style's sources."""
    found = {}
    for cpp in sources:
        for key, line in parser_keywords(cpp).items():
            found.setdefault(key, f"{cpp.relative_to(root)}:{line}")
    return found


# ---- doc pages ----

def page_path(root, style):
    stem = style.name.replace("/", "_")
    return root / DOC / (f"{stem}.rst" if style.kind == "command" else f"{style.kind}_{stem}.rst")


def headings(lines):
    """(line index of the title, level) of every section title, the levels numbered in the order
    their underline characters first appear, as reStructuredText ranks them."""
    order, found = [], []
    for i in range(1, len(lines)):
        under, title = lines[i].rstrip(), lines[i - 1].strip()
        if title and re.fullmatch(r"([=\-~\"'^*+#:.`_])\1{2,}", under) and len(under) >= len(title) \
                and not re.fullmatch(r"([=\-~\"'^*+#:.`_])\1*", title):
            if under[0] not in order:
                order.append(under[0])
            found.append((i - 1, order.index(under[0])))
    return found


def syntax_section(lines):
    """(first, last + 1) line indices of the Syntax section's body; (0, 0) without one."""
    titles = headings(lines)
    for k, (i, level) in enumerate(titles):
        if lines[i].strip() == "Syntax":
            end = next((j for j, lv in titles[k + 1:] if lv <= level), len(lines))
            return i + 2, end
    return 0, 0


def indent(line):
    return len(line) - len(line.lstrip())


def parsed_literal_blocks(lines, first, last):
    """Each parsed-literal block between lines first and last, as a list of (index, line): the
    lines after the directive that are blank or indented deeper than it."""
    blocks, i = [], first
    while i < last:
        if lines[i].strip() == ".. parsed-literal::":
            depth, block, i = indent(lines[i]), [], i + 1
            while i < last and (not lines[i].strip() or indent(lines[i]) > depth):
                if lines[i].strip():
                    block.append((i, lines[i]))
                i += 1
            blocks.append(block)
        else:
            i += 1
    return blocks


def block_keywords(block):
    """keyword -> index of its item: the *word* marks before the "=" of the block's least indented
    lines (`*every* value = T`, `*mass* or *speed* = ...`); the deeper lines describe the values
    (*yes*, *none*, *binary* there are values, not keywords)."""
    found = {}
    if not block:
        return found
    depth = min(indent(line) for _, line in block)
    for i, line in block:
        if indent(line) == depth:
            for key in re.findall(r"\*([^*\s]+)\*", line.split("=", 1)[0]):
                found.setdefault(key, i)
    return found


def page_keywords(page):
    """keyword -> line of its item in the Syntax section's parsed-literal blocks, and only there:
    the syntax line and the bullets also name placeholders and values."""
    lines = page.read_text(encoding="utf-8").splitlines()
    found = {}
    for block in parsed_literal_blocks(lines, *syntax_section(lines)):
        for key, i in block_keywords(block).items():
            found.setdefault(key, i + 1)
    return found


# ---- the check ----

def check_style(root, style, sources, accepted, page, listed):
    """One line per disagreement of the style's parser and its page."""
    rel_page = page.relative_to(root)
    files = ", ".join(str(s.relative_to(root)) for s in sources)
    if not sources:
        return [f"{style}: no .cpp file in {SRC} defines class {style.cls or '?'}; page {rel_page}"]
    if not page.exists():    # a style without a page fails even with positional arguments only
        return [f"{style}: no page {rel_page} for the style of {files}"]
    problems = [f"{style}: keyword '{key}' accepted by the parser ({where}) is missing from the Syntax "
                f"section of {rel_page}" for key, where in sorted(accepted.items()) if key not in listed]
    problems += [f"{style}: keyword '{key}' listed in the Syntax section of {rel_page}:{line} is not "
                 f"accepted by the parser ({files})" for key, line in sorted(listed.items()) if key not in accepted]
    return problems


def orphan_pages(root, claimed):
    """Pages with Syntax keywords that belong to no style (a renamed or removed style)."""
    return [f"{page.relative_to(root)}: Syntax keywords {', '.join(sorted(page_keywords(page)))} but no "
            f"style of {SRC} has this page" for page in sorted((root / DOC).glob("*.rst"))
            if page not in claimed and page_keywords(page)]


def report(style, sources, accepted, page, listed, root):
    print(f"{style} (class {style.cls or '?'}, from {style.origin})")
    print(f"  sources: {', '.join(str(s.relative_to(root)) for s in sources) or 'none'}")
    print(f"  parser:  {', '.join(f'{k} ({w})' for k, w in sorted(accepted.items())) or 'positional only'}")
    print(f"  page:    {page.relative_to(root)}: "
          f"{', '.join(f'{k} (line {n})' for k, n in sorted(listed.items())) or 'no keywords'}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("root", nargs="?", default=Path(__file__).resolve().parent.parent, type=Path,
                        help="the repository (default: the one this script is in)")
    parser.add_argument("--verbose", action="store_true", help="print what was extracted, style by style")
    args = parser.parse_args()
    root = args.root.resolve()
    if not (root / SRC).is_dir():
        parser.error(f"{root} has no {SRC}")
    styles, notes = find_styles(root / SRC)
    if not styles:
        parser.error(f"no style macros or plugin registrations in {root / SRC}")
    problems, nkeys, claimed = [], 0, set()
    for style in styles:
        sources = style_sources(root / SRC, style.cls) if style.cls else []
        accepted = style_keywords(root, sources)
        page = page_path(root, style)
        listed = page_keywords(page) if page.exists() else {}
        claimed.add(page)
        nkeys += len(accepted)
        if args.verbose:
            report(style, sources, accepted, page, listed, root)
        problems += check_style(root, style, sources, accepted, page, listed)
    problems += orphan_pages(root, claimed)
    if args.verbose:
        for note in notes:
            print(f"note: {note}")
    for problem in problems:
        print(problem)
    if problems:
        print(f"doc keywords: {len(styles)} styles, {nkeys} keywords, {len(problems)} "
              f"problem{'s' if len(problems) != 1 else ''}")
        return 1
    print(f"doc keywords: {len(styles)} styles, {nkeys} keywords, all on their pages")
    return 0


if __name__ == "__main__":
    sys.exit(main())
