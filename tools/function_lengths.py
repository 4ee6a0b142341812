#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Lists the longest function bodies of the tree (issue 24: "no function over 120 lines").

A function is a definition whose header line ends in '{' and whose brace depth at that point is
the depth of a namespace or a class body (so lambdas and blocks inside a body count towards their
function). It works on clang-formatted code (.clang-format), which puts a definition's '{' at the
end of its header line. Comments and string/char literals are blanked before braces are counted.

  tools/function_lengths.py [--top N] [--max LINES] [--exempt FILE:FUNC ...] [paths...]

With --max, exits 1 when a function other than the exempt ones is longer (data tables such as
the scenario's key schema are exempt by name).
"""
import argparse
import os
import re
import sys

SCOPE_RE = re.compile(r'^\s*(?:template\s*<.*>\s*)?(?:namespace\b|(?:class|struct|union|enum)\b(?!.*\()|extern\s+"C")')
CONTROL = ('if', 'for', 'while', 'switch', 'catch', 'do', 'else', 'try', 'return')


def blank(text):
    """Comments, strings and chars replaced by spaces (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith('//', i):
            j = text.find('\n', i)
            j = n if j < 0 else j
            out.append(' ' * (j - i)); i = j
        elif text.startswith('/*', i):
            j = text.find('*/', i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r'[^\n]', ' ', text[i:j])); i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            if m:
                end = ')' + m.group(1) + '"'
                j = text.find(end, i)
                j = n if j < 0 else j + len(end)
                out.append(re.sub(r'[^\n]', ' ', text[i:j])); i = j
            else:
                out.append(c); i += 1
        elif c == "'" and i > 0 and text[i - 1].isalnum():
            out.append(c); i += 1  # a digit separator (1'000'000), not a character literal
        elif c in '"\'':
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == '\\' else 1
            out.append(' ' * (min(j + 1, n) - i)); i = j + 1
        else:
            out.append(c); i += 1
    return ''.join(out)


def functions(path):
    with open(path, encoding='utf-8', errors='replace') as f:
        lines = blank(f.read()).split('\n')
    stack = []  # one entry per open brace: ('scope'|'func'|'block', name, start line)
    result = []
    header = []
    for ln, line in enumerate(lines, 1):
        stripped = line.strip()
        header.append(stripped)
        if stripped.endswith(';') or stripped.endswith('}') or not stripped:
            header = [] if not stripped.endswith(',') else header
        for ch in line:
            if ch == '{':
                in_func = any(k == 'func' for k, _, _ in stack)
                text = ' '.join(header[-6:])
                kind = 'block'
                name = ''
                if not in_func:
                    if SCOPE_RE.match(text.split('{')[0] + ' ') or text.rstrip().endswith('= {') or '=' in text.split('(')[0]:
                        kind = 'scope'
                    elif '(' in text and not text.split('(')[0].strip().split(' ')[-1] in CONTROL:
                        kind = 'func'
                        m = re.findall(r'([~\w:<>]+)\s*\(', text)
                        name = m[0] if m else '?'
                    else:
                        kind = 'scope'
                stack.append((kind, name, ln))
                header = []
            elif ch == '}':
                if stack:
                    kind, name, start = stack.pop()
                    if kind == 'func':
                        result.append((ln - start + 1, path, start, name))
    return result


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--top', type=int, default=10)
    ap.add_argument('--max', type=int, default=0)
    ap.add_argument('--exempt', nargs='*', default=[])
    ap.add_argument('paths', nargs='*', default=['core', 'widgets', 'app'])
    a = ap.parse_args()
    allf = []
    for p in a.paths:
        for root, _, files in os.walk(p):
            for fn in files:
                if fn.endswith(('.cpp', '.h')):
                    allf += functions(os.path.join(root, fn))
    allf.sort(reverse=True)
    for n, path, start, name in allf[:a.top]:
        print(f'{n:5d}  {path}:{start}  {name}')
    if a.max:
        over = [f for f in allf if f[0] > a.max and not any(
            f[1].endswith(e.split(':')[0]) and f[3].endswith(e.split(':')[1]) for e in a.exempt)]
        if over:
            print(f'{len(over)} functions over {a.max} lines', file=sys.stderr)
            return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
