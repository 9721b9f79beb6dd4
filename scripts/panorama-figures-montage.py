#!/usr/bin/env python3
# Builds docs/images/panorama_figures.png (the montage of the widgets paper's keyframe panorama
# figures, section 11) from the committed scenes/panorama_*.json (docs/PANORAMA_FIGURES.md).
# Needs a build (scripts/setup.sh; POLYVIEW=path overrides build/cli/polyview) and oiiotool.
# Usage: scripts/panorama-figures-montage.py
import json, os, subprocess, copy, tempfile
root=os.path.dirname(os.path.dirname(os.path.abspath(__file__))); tmp=tempfile.mkdtemp()
polyview=os.environ.get('POLYVIEW', os.path.join(root, 'build/cli/polyview'))
env=dict(os.environ, POLYVIEW_DATA=os.environ.get('POLYVIEW_DATA', os.path.expanduser('~/.cache/polyview-data')))
font='/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf'
W=900; w=450; h=180  # every panorama scene is 600x240 (2.5:1); panels keep that ratio
def render(name):
    s=copy.deepcopy(json.load(open(f'{root}/scenes/{name}.json')))
    assert s['output']['width']*h==s['output']['height']*w, name
    s['output']['width']=w; s['output']['height']=h
    p=f'{tmp}/{name}.json'; json.dump(s, open(p,'w'))
    subprocess.run([polyview,'render',p,'-o',f'{tmp}/{name}.png'],check=True,env=env,
                   stdout=subprocess.DEVNULL,stderr=subprocess.DEVNULL)
    return f'{tmp}/{name}.png'
def label(png, text, size=13):
    out=png.replace('.png','_l.png')
    subprocess.run(['oiiotool',png,'--text:x=6:y=%d:size=%d:color=0.05,0.05,0.05:font=%s'%(size+3,size,font),text,'-o',out],check=True)
    return out
def compose(items, cw, ch, out):
    cmd=['oiiotool','--pattern','constant:color=1,1,1,1',f'{cw}x{ch}','4']
    for p,x,y in items: cmd+=[p,'--swap','--paste',f'+{x}+{y}']
    subprocess.run(cmd+['-d','uint8','-o',out],check=True)
panels=[('panorama_fig16_bunny_three','Fig. 16c: 3 keyframes, initial destinations'),
        ('panorama_fig16_bunny_widened','Fig. 16d: destinations widened'),
        ('panorama_fig17_dragon_eleven','Fig. 17: 11 keyframes, continuous blend'),
        ('panorama_paper_blend','Fig. 17 with blend "paper": jumps at borders'),
        ('panorama_fig15_occlusion_off','Fig. 15c: occlusion check off'),
        ('panorama_fig15_occlusion_on','Fig. 15e: occlusion check on'),
        ('panorama_fig18_front_back','Fig. 18: front and back keyframes')]
g=4; items=[]
for i,(n,t) in enumerate(panels): items.append((label(render(n),t),(i%2)*(w+g),(i//2)*(h+g)))
rows=(len(panels)+1)//2
compose(items, 2*w+g, rows*(h+g)-g, root+'/docs/images/panorama_figures.png')
