BOX BARGE 200 X 40 X 10 FT
1234\ABC
\Origin at the forward perpendicular, on the baseline at the centreplane.
L:200
W:40
P:M
N:2
OL:FP
OT:Centerplane
OV:Baseline
*
BOX
3
0,4
0,0
20,0
20,10
0,10
100, 4
0., 0.
20., 0., 1
20., 10., 0, 0, DK
0., 10.
200,4
0,0
20,0
20,10
0,10
0,0,0
PROP,2
0,0,0,0,0,0,0,0,0,0
10,80000,100,0,5,8000,100,0,10,10
*
TANK
2
50,4
5,1
15,1
15,9
5,9
100,4
5,1
15,1
15,9
5,9
**
HULL
0
1.
0,0,0
BOX
0,0,0
**
FOT1.S
1
0.98
0,0,0
TANK
***
HULL\Box barge hull
SALT WATER
1
1.025
0,0,0
1
HULL
***
FOT1.S\Fuel oil 1 stbd
FUEL OIL
4
0.95
50,10,1
1
FOT1.S
2
75,10,1
75,10,12
-1
0.5
*CRT
1,Vent
100,0,12
****
