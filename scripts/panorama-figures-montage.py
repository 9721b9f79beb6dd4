#!/usr/bin/env python3
# Builds docs/images/panorama_figures.png (the montage of the widgets paper's keyframe panorama
# figures, section 11) from the committed scenes/panorama_*.json (docs/PANORAMA_FIGURES.md).
# Needs a build (scripts/setup.sh; POLYVIEW=path overrides build/cli/polyview) and oiiotool.
# Usage: scripts/panorama-figures-montage.py
from figure_montage import ROOT, compose, label, load, render
W=900; w=450; h=180  # every panorama scene is 600x240 (2.5:1); panels keep that ratio
panels=[('panorama_fig16_bunny_three','Fig. 16c: 3 keyframes, initial destinations'),
        ('panorama_fig16_bunny_widened','Fig. 16d: destinations widened'),
        ('panorama_fig17_dragon_eleven','Fig. 17: 11 keyframes, continuous blend'),
        ('panorama_paper_blend','Fig. 17 with blend "paper": jumps at borders'),
        ('panorama_fig15_occlusion_off','Fig. 15c: occlusion check off'),
        ('panorama_fig15_occlusion_on','Fig. 15e: occlusion check on'),
        ('panorama_fig18_front_back','Fig. 18: front and back keyframes')]
g=4; items=[]
for i,(n,t) in enumerate(panels): items.append((label(render(load(n),n,w,h),t),(i%2)*(w+g),(i//2)*(h+g)))
rows=(len(panels)+1)//2
compose(items, 2*w+g, rows*(h+g)-g, ROOT+'/docs/images/panorama_figures.png')
