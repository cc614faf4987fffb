#!/usr/bin/env python3
# The bias of the equal_area map's upper-hemisphere illuminance as Candela computes it
# (transport/environment_light.cpp, environmentUpperIlluminance): each pixel's cosine-weighted
# solid angle is its centre's z times 4 pi / N^2, except the pixels within 3 sqrt(Omega) of the
# horizon (8 x 8 sub-points). For a constant map the exact value is pi; printed: E/pi - 1 with
# that rule and with pure centre cosines. The square -> sphere map is pbrt-v4's
# EqualAreaSquareToSphere (geometry/equal_area_sphere.h), written out again here.
import math
def sq2sph(px,py):
    u=2*px-1; v=2*py-1; up=abs(u); vp=abs(v)
    sd=1-(up+vp); d=abs(sd); r=1-d
    phi=(1 if r==0 else (vp-up)/r+1)*math.pi/4
    z=math.copysign(1-r*r, sd)
    c=math.copysign(math.cos(phi),u); s=math.copysign(math.sin(phi),v)
    k=r*math.sqrt(max(0,2-r*r))
    return (c*k,s*k,z)
for N in (16,32,64,128):
    om=4*math.pi/N/N; tot=0; tot_centre=0
    for y in range(N):
        for x in range(N):
            zc=sq2sph((x+.5)/N,(y+.5)/N)[2]
            tot_centre+=max(zc,0)*om
            if abs(zc)>3*math.sqrt(om):
                tot+= zc*om if zc>0 else 0
            else:
                s=0
                for j in range(8):
                    for i in range(8):
                        s+=max(0,sq2sph((x+(i+.5)/8)/N,(y+(j+.5)/8)/N)[2])
                tot+=s/64*om
    print(N, "code rule: E/pi-1 = %.3e"%(tot/math.pi-1), " pure centres: %.3e"%(tot_centre/math.pi-1))
