#!/usr/bin/env python3
"""Checks every `](FILE#anchor)` and `](#anchor)` link of README.md, bench/README.md and docs/*.md
against the headings of the file it points to, by GitHub's rule for heading anchors (lower
case, punctuation but - and _ dropped, spaces to -, -1, -2 for repeats). Run from the project's
root: python3 scripts/check_doc_anchors.py; exits 1 and names each broken link."""
import re,sys,glob,os
def slug(h):
    h=h.strip().lower()
    h=re.sub(r'[^\w\- ]','',h)  # GitHub: drop punctuation except - and _ ; keep spaces
    return h.replace(' ','-')
def headings(path):
    out={}; infence=False
    for line in open(path):
        if line.startswith('```'): infence=not infence; continue
        if infence: continue
        m=re.match(r'^(#{1,6})\s+(.*?)\s*#*\s*$',line)
        if m:
            t=re.sub(r'`','',m.group(2)); t=re.sub(r'\[([^\]]*)\]\([^)]*\)',r'\1',t)
            s=slug(t); n=out.get(s,-1)+1; out[s]=n
    res=set()
    for s,n in out.items():
        res.add(s); [res.add(f"{s}-{i}") for i in range(1,n+1)]
    return res
files=['README.md','bench/README.md']+glob.glob('docs/*.md')
bad=0
for f in files:
    text=open(f).read()
    for m in re.finditer(r'\]\(([^)\s]*?)#([^)\s]+)\)',text):
        target,anchor=m.group(1),m.group(2)
        tf=os.path.normpath(os.path.join(os.path.dirname(f),target)) if target else f
        if not tf.endswith('.md') or not os.path.exists(tf): continue
        if anchor not in headings(tf):
            bad+=1; print(f"{f}: ({target}#{anchor}) -> no heading in {tf}")
print(bad,'broken')
sys.exit(1 if bad else 0)
