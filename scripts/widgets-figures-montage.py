#!/usr/bin/env python3
# Builds docs/images/widgets_figures.png (the montage of the widgets paper's figures) from the
# committed scenes/widgets_*.json plus a few one-edit variants (docs/WIDGETS_FIGURES.md lists them).
# Needs a build (scripts/setup.sh; POLYVIEW=path overrides build/cli/polyview) and oiiotool.
# Usage: scripts/widgets-figures-montage.py
import copy
from figure_montage import ROOT, TMP, compose, label, load, render
W=900
def plain(scene):  # the default camera alone: no widgets
    s=copy.deepcopy(scene); del s['widgets']; return s
def without(scene, widget_id):
    s=copy.deepcopy(scene); s['widgets']=[w for w in s['widgets'] if w['id']!=widget_id]; return s
def row(panels, w, h, name):  # panels side by side, each w x h
    compose([(p,i*w,0) for i,p in enumerate(panels)], W, h, f'{TMP}/{name}.png'); return f'{TMP}/{name}.png'
rows=[]
# Figs. 3 and 20: the helix, one unwrap, chained unwraps
f3=load('widgets_fig3_unwrap_helix')
rows.append((row([label(render(plain(f3),'f3_a',300,200),'Fig. 3a: default view, no widget'),
                  label(render(f3,'f3_b',300,200),'Fig. 3: unwrap of a back coil'),
                  label(render(load('widgets_fig20_chained_unwrap'),'f20',300,200),'Fig. 20: 3 chained unwraps')],300,200,'row3'),200))
# Fig. 4: the default camera orbits, the destination follows
rows.append((row([label(render(load(f'widgets_fig4_orbit_{i}'),f'f4_{i}',225,150),f'Fig. 4: orbit {60*i} deg',12) for i in range(4)],225,150,'row4'),150))
# Figs. 6 and 13: the dragon's two hind feet
f6=load('widgets_fig6_dragon_sides')
rows.append((row([label(render(f6,'f6',450,225),'Fig. 6: the far hind foot unwrapped beside the near one'),
                  label(render(load('widgets_fig13_unwrap_fisheye'),'f13',450,225),'Fig. 13: + fish-eye (m = 2.5) on the near foot')],450,225,'row6'),225))
# Figs. 10 and 11: clipping the knotted mug
f10=load('widgets_fig10_clip_mug'); f11=load('widgets_fig11_clip_offscreen')
rows.append((row([label(render(f10,'f10',300,200),'Fig. 10: inner knot clipped out'),
                  label(render(plain(f11),'f11_a',300,200),'Fig. 11a: the mug fills the screen'),
                  label(render(f11,'f11_b',300,200),'Fig. 11b: panned and zoomed out')],300,200,'row10'),200))
# Fig. 12: fish-eye in steps
f12=load('widgets_fig12_fisheye_1')
rows.append((row([label(render(plain(f12),'f12_0',225,150),'Fig. 12: m = 1',12)]+
                 [label(render(load(f'widgets_fig12_fisheye_{i}'),f'f12_{i}',225,150),f'm = {m}',12) for i,m in ((1,1.5),(2,2.5),(3,4))],225,150,'row12'),150))
# Fig. 19: two clipping widgets and a child fish-eye
f19=load('widgets_fig19_clip_child_fisheye')
rows.append((row([label(render(plain(f19),'f19_a',300,150),'Fig. 19a: default view'),
                  label(render(without(f19,'contact'),'f19_c',300,150),'Fig. 19c: two clipping widgets'),
                  label(render(f19,'f19_e',300,150),'Fig. 19e: + child fish-eye')],300,150,'row19'),150))
g=4; y=0; items=[]
for p,h in rows: items.append((p,0,y)); y+=h+g
compose(items, W, y-g, ROOT+'/docs/images/widgets_figures.png')
