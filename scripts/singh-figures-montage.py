#!/usr/bin/env python3
# Builds docs/images/singh_figures.png (the README's montage of Singh's figures) from the committed
# scenes plus a few one-edit variants (docs/SINGH_FIGURES.md lists them). Needs a build
# (scripts/setup.sh) and oiiotool. Usage: scripts/singh-figures-montage.py
import copy
from figure_montage import ROOT, TMP, compose, load, render
from figure_montage import label as label_at


def label(png, text, dark=False):  # this montage's style: 15 px text at (8, 20)
    return label_at(png, text, size=15, x=8, y=20, dark=dark)


def linear(scene, i):
    s=copy.deepcopy(scene); c={k:v for k,v in s['cameras'][i].items() if k in ('eye','center','up','fov_y','near','far')}
    del s['cameras']; s.pop('master',None); s.pop('blend',None); s['camera']=c; return s
# Fig. 6
f6=load('singh_fig6_directional')
a=label(render(linear(f6,0),'f6_a',300,120),'camera 0 alone')
b=label(render(linear(f6,1),'f6_b',300,120),'camera 1 alone')
c=label(render(f6,'f6_c',600,240),'Fig. 6: directional influence, one seamless panorama')
compose([(a,0,0),(b,0,120),(c,300,0)],900,240,f'{TMP}/row6.png')
# Fig. 7
f7=load('singh_fig7_positional')
f7b=copy.deepcopy(f7); f7b['cameras']=f7b['cameras'][:2]
a=label(render(f7,'f7_a',450,300),'Fig. 7a: head camera active (positional)')
b=label(render(f7b,'f7_b',450,300),'Fig. 7b: head camera removed')
compose([(a,0,0),(b,450,0)],900,300,f'{TMP}/row7.png')
# Fig. 9
f9=load('singh_fig9_head_panorama'); f9b=copy.deepcopy(f9); f9b['cameras']=f9b['cameras'][:2]
a=label(render(f9b,'f9_a',300,200),'Fig. 9a: two-camera panorama')
b=label(render(f9,'f9_b',300,200),'Fig. 9d: + nose camera, moved down')
c=label(render(load('singh_fig9_depth_flip'),'f9_c',300,200),'nose camera z1 = 0.95: in front')
compose([(a,0,0),(b,300,0),(c,600,0)],900,200,f'{TMP}/row9.png')
# Case study II
cu=load('singh_case2_cube')
out=copy.deepcopy(cu); del out['cameras']; out.pop('blend',None); out['camera']={"eye":[3.6,2.7,5.0],"center":[0,0,0],"fov_y":40,"near":0.1,"far":20}
for m in out['meshes']: m['subdivide']=0
a=label(render(out,'c_a',300,200),'Fig. 10: the cube from outside',True)
b=label(render(cu,'c_b',300,200),'Fig. 11a: 8 cameras at its centre',True)
c=label(render(load('singh_case2_cube_inside_out'),'c_c',300,200),'Fig. 11b: turned inside out',True)
compose([(a,0,0),(b,300,0),(c,600,0)],900,200,f'{TMP}/rowc.png')
g=4
compose([(f'{TMP}/row6.png',0,0),(f'{TMP}/row7.png',0,240+g),(f'{TMP}/row9.png',0,540+2*g),(f'{TMP}/rowc.png',0,740+3*g)],900,940+3*g,ROOT+'/docs/images/singh_figures.png')
