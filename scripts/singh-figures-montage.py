#!/usr/bin/env python3
# Builds docs/images/singh_figures.png (the README's montage of Singh's figures) from the committed
# scenes plus a few one-edit variants (docs/SINGH_FIGURES.md lists them). Needs a build
# (scripts/setup.sh) and oiiotool. Usage: scripts/singh-figures-montage.py
import json, os, subprocess, copy, tempfile
root=os.path.dirname(os.path.dirname(os.path.abspath(__file__))); tmp=tempfile.mkdtemp()
polyview=os.path.join(root, 'build/cli/polyview')
env=dict(os.environ, POLYVIEW_DATA=os.path.expanduser('~/.cache/polyview-data'))
font='/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf'
def load(n): return json.load(open(f'{root}/scenes/{n}.json'))
def render(scene, name, w, h):
    s=copy.deepcopy(scene); s['output']['width']=w; s['output']['height']=h
    p=f'{tmp}/{name}.json'; json.dump(s, open(p,'w'))
    subprocess.run([polyview,'render',p,'-o',f'{tmp}/{name}.png'],check=True,env=env,stdout=subprocess.DEVNULL)
    return f'{tmp}/{name}.png'
def linear(scene, i):
    s=copy.deepcopy(scene); c={k:v for k,v in s['cameras'][i].items() if k in ('eye','center','up','fov_y','near','far')}
    del s['cameras']; s.pop('master',None); s.pop('blend',None); s['camera']=c; return s
def label(png, text, out, dark=False):
    col='0.05,0.05,0.05' if not dark else '0.95,0.95,0.95'
    subprocess.run(['oiiotool',png,'--text:x=8:y=20:size=15:color=%s:font=%s'%(col,font),text,'-o',out],check=True)
    return out
def compose(items, w, h, out):
    cmd=['oiiotool','--pattern','constant:color=1,1,1,1',f'{w}x{h}','4']
    for p,x,y in items: cmd+=[p,'--swap','--paste',f'+{x}+{y}']
    subprocess.run(cmd+['-d','uint8','-o',out],check=True)
# Fig. 6
f6=load('singh_fig6_directional')
a=label(render(linear(f6,0),'f6_a',300,120),'camera 0 alone',f'{tmp}/f6_a_l.png')
b=label(render(linear(f6,1),'f6_b',300,120),'camera 1 alone',f'{tmp}/f6_b_l.png')
c=label(render(f6,'f6_c',600,240),'Fig. 6: directional influence, one seamless panorama',f'{tmp}/f6_c_l.png')
compose([(a,0,0),(b,0,120),(c,300,0)],900,240,f'{tmp}/row6.png')
# Fig. 7
f7=load('singh_fig7_positional')
f7b=copy.deepcopy(f7); f7b['cameras']=f7b['cameras'][:2]
a=label(render(f7,'f7_a',450,300),'Fig. 7a: head camera active (positional)',f'{tmp}/f7_a_l.png')
b=label(render(f7b,'f7_b',450,300),'Fig. 7b: head camera removed',f'{tmp}/f7_b_l.png')
compose([(a,0,0),(b,450,0)],900,300,f'{tmp}/row7.png')
# Fig. 9
f9=load('singh_fig9_head_panorama'); f9b=copy.deepcopy(f9); f9b['cameras']=f9b['cameras'][:2]
a=label(render(f9b,'f9_a',300,200),'Fig. 9a: two-camera panorama',f'{tmp}/f9_a_l.png')
b=label(render(f9,'f9_b',300,200),'Fig. 9d: + nose camera, moved down',f'{tmp}/f9_b_l.png')
c=label(render(load('singh_fig9_depth_flip'),'f9_c',300,200),'nose camera z1 = 0.95: in front',f'{tmp}/f9_c_l.png')
compose([(a,0,0),(b,300,0),(c,600,0)],900,200,f'{tmp}/row9.png')
# Case study II
cu=load('singh_case2_cube')
out=copy.deepcopy(cu); del out['cameras']; out.pop('blend',None); out['camera']={"eye":[3.6,2.7,5.0],"center":[0,0,0],"fov_y":40,"near":0.1,"far":20}
for m in out['meshes']: m['subdivide']=0
a=label(render(out,'c_a',300,200),'Fig. 10: the cube from outside',f'{tmp}/c_a_l.png',True)
b=label(render(cu,'c_b',300,200),'Fig. 11a: 8 cameras at its centre',f'{tmp}/c_b_l.png',True)
c=label(render(load('singh_case2_cube_inside_out'),'c_c',300,200),'Fig. 11b: turned inside out',f'{tmp}/c_c_l.png',True)
compose([(a,0,0),(b,300,0),(c,600,0)],900,200,f'{tmp}/rowc.png')
g=4
compose([(f'{tmp}/row6.png',0,0),(f'{tmp}/row7.png',0,240+g),(f'{tmp}/row9.png',0,540+2*g),(f'{tmp}/rowc.png',0,740+3*g)],900,940+3*g,root+'/docs/images/singh_figures.png')
