# Exact crossovers of three discrete loops with integrators (order 1 to 3) at T = 0.01 s,
# L(z) = K (z - a)^(m-1) / (z - 1)^m with the coefficients rounded to double exactly as the
# test builds them, found in 40-digit arithmetic (mpmath) by bracketing and bisection.
import mpmath as mp
mp.mp.dps = 40
T = 0.01
def polymul(a,b):
    out=[0.0]*(len(a)+len(b)-1)
    for i,x in enumerate(a):
        for j,y in enumerate(b): out[i+j]+=x*y
    return out
def loop(order, K, a):
    num=[K]
    for _ in range(order-1): num=polymul(num,[1.0,-a])
    den=[1.0]
    for _ in range(order): den=polymul(den,[1.0,-1.0])
    return num,den
def ev(p,z):
    v=mp.mpc(0)
    for c in p: v=v*z+mp.mpf(c)
    return v
def L(num,den,th):
    z=mp.expj(th); return ev(num,z)/ev(den,z)
def bisect(f,lo,hi):
    flo=f(lo)
    for _ in range(200):
        mid=(lo+hi)/2; fm=f(mid)
        if (fm>0)==(flo>0): lo,flo=mid,fm
        else: hi=mid
    return (lo+hi)/2
for order,K,a in [(1,0.5,0.0),(2,0.02,0.99),(3,0.02,0.992)]:
    num,den=loop(order,K,a)
    grid=[mp.mpf(10)**(-6+ (mp.log10(mp.pi)+6)*i/20000) for i in range(20001)]
    grid[-1]=mp.pi
    im=lambda th: mp.im(L(num,den,th))
    g=lambda th: abs(L(num,den,th))-1
    print("order",order,"K",K,"a",a,"num",num,"den",den)
    for name,f in (("phase",im),("gain",g)):
        vals=[f(t) for t in grid]
        for i in range(len(grid)-1):
            if vals[i]==0 or (vals[i]>0)!=(vals[i+1]>0):
                th=bisect(f,grid[i],grid[i+1]); l=L(num,den,th)
                if name=="phase":
                    print(" phase w=%s  ReL=%s GM=%s"%(mp.nstr(th/T,22),mp.nstr(mp.re(l),22),mp.nstr(-1/mp.re(l),22)))
                else:
                    pm=180+mp.degrees(mp.arg(l))
                    if pm>180: pm-=360
                    print(" gain  w=%s  PM=%s"%(mp.nstr(th/T,22),mp.nstr(pm,22)))
    lpi=L(num,den,mp.pi); print(" at nyquist L=",mp.nstr(lpi,22))

# The same triple-integrator loop realised as three sampled integrators in series,
# x+ = A x + B u with A = [[1, T, 0], [0, 1, T], [0, 0, 1]], B = (0, 0, 1), and
# y = (c1, c2, c3) x: G = c1 T^2/(z-1)^3 + c2 T/(z-1)^2 + c3/(z-1) with the partial-fraction
# coefficients computed in double exactly as the test computes them.
K, a = 0.02, 0.992
e = 1.0 - a
c1, c2, c3 = K * e * e / (T * T), 2.0 * K * e / T, K
print("chain c =", repr(c1), repr(c2), repr(c3))
def Lchain(th):
    z = mp.expj(th); d = z - 1; t = mp.mpf(T)
    return mp.mpf(c1) * t * t / d**3 + mp.mpf(c2) * t / d**2 + mp.mpf(c3) / d
grid=[mp.mpf(10)**(-6+ (mp.log10(mp.pi)+6)*i/20000) for i in range(20001)]
grid[-1]=mp.pi
for name,f in (("phase",lambda th: mp.im(Lchain(th))),("gain",lambda th: abs(Lchain(th))-1)):
    vals=[f(t) for t in grid]
    for i in range(len(grid)-1):
        if vals[i]==0 or (vals[i]>0)!=(vals[i+1]>0):
            th=bisect(f,grid[i],grid[i+1]); l=Lchain(th)
            if name=="phase":
                print(" chain phase w=%s GM=%s"%(mp.nstr(th/T,22),mp.nstr(-1/mp.re(l),22)))
            else:
                pm=180+mp.degrees(mp.arg(l))
                if pm>180: pm-=360
                print(" chain gain  w=%s PM=%s"%(mp.nstr(th/T,22),mp.nstr(pm,22)))
print(" chain at nyquist GM=", mp.nstr(-1/mp.re(Lchain(mp.pi)),22))
