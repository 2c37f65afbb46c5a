C     FREE PISTON GASIFIER SIMULATION - MAIN PROGRAM (K. C. COWAN, 1965)
C     APPENDIX B OF THE MEMO WITH EVERY OPTIONAL BLOCK OF APPENDIX D
C     PUT BACK. LISTINGS/NOTES.MD GIVES EVERY READING.
C     EXAMPLE (MEMO APP. E) - SET S SW 4, RUN - CARDS ARE READ, PAUSE 7.
C     SET S SW 3, RUN - TYPES  1/   60.000000 ... (THE PARAMETERS).
C     COLS 73-80 CARRY THE MEMO'S CODES X, T1, T2, T3, VS. CODE R MARKS
C     A CARD NOT PRINTED IN THE MEMO (NOTES.MD PART R).
C     KNOWN INACCURACIES - THE CARDS CODED R (1865, THE BRANCH TO 352,
C     GO TO 370/375, J=J+1) ARE RECONSTRUCTED, 385 KEEPS FOUR CHANNELS.
      DIMENSION Y(2),Z(2),C(60),CS(15),CSM(15),SC(12),A(4),B(4),D(4)
      COMMON C,A,B,D
      EQUIVALENCE (PB,C(1)),(PC,C(2)),(PD,C(3)),(VB,C(4)),(VC,C(5)),
     1 (VD,C(6)),(X,C(7)),(Y(1),C(8)),(Z(1),C(10)),(PBREF,C(12)),
     2 (YEXH,C(15)),(YINIT,C(16)),(PBINIT,C(17)),(PDEL1,C(18)),
     3 (PCINT,C(19)),(PATM,C(20)),(G1,C(21)),(G2,C(22)),(G3,C(23)),
     4 (G4,C(24)),(G5,C(25)),(H,C(26)),(F1,C(27)),(TAMB,C(28)),(FRICT,
     5 C(29)),(PDMAX,C(30)),
     6 (PINL,C(36)),(PDEL,C(37)),(B0,C(38)),(C0,C(39)),(D0,C(40)),(Y0,
     7 C(41)),(Y00,C(42)),(YB,C(43)),(YC,C(44)),(YD,C(45)),(PD01,C(46)),
     8 (WK,C(47))
      A(1)=0.5
      A(2)=0.292893219
      A(3)=1.707106781
      A(4)=.1666666666667
      B(1)=0.
      B(2)=1.
      B(3)=1.
      B(4)=2.
      D(1)=0.5
      D(2)=.292893219
      D(3)=1.707106781
      D(4)=0.5
      CALL DMATH1(PD,AD,PB,AB,PC,AC,PNB,FRICT,Y(2),WK)
C     INITIALIZES SYMBOL SUBROUTINE TO CALCULATE ACCELERATION
C     READ IN PARAMETERS
      IF(SENSE SWITCH 4) 104,106                                        X
C     S SW 4 SET FOR CARD INPUT, RESET FOR TAPE INPUT
  104 READ 500,CS                                                       X
  500 FORMAT(9F8.2/6F8.2)                                               X
  105 READ 505,C(12),(C(I),I=15,35),AB,AC,AD,CYB,CYC,CYD,W,YOML,VREC,   X
     1 XK1,XK2,XK4,XK5,K1,K2,K3,K4,K5,MO,NUM,NC,N1,N2,J1                X
  505 FORMAT(F12.6/6F12.6/5F12.6/6F12.6/4F12.6/6F12.6/3F12.6/4F12.6/11I5X
     1)                                                                 X
      H1=H                                                              VS
      GO TO 107                                                         X
  106 ACCEPT TAPE 500,CS                                                X
      ACCEPT TAPE 505,C(12),(C(I),I=15,35),AB,AC,AD,CYB,CYC,CYD,W,YOML, X
     1 VREC,XK1,XK2,XK4,XK5,K1,K2,K3,K4,K5,MO,NUM,NC,N1,N2,J1           X
      H1=H                                                              VS
  107 IF(SENSE SWITCH 3) 101,112                                        T2
  101 TYPE 500,CS                                                       T2
      GO TO 102                                                         T2
  109 TYPE 514,J                                                        X
  514 FORMAT(/$NUMBER OF INTEGRATION STEPS -$I6)                        X
      J=0                                                               X
      JJ=0                                                              X
  110 TYPE 515                                                          X
  515 FORMAT(/$RESTARTING$//)                                           X
  112 IF(MO-2) 111,111,425                                              X
  111 CALL PENUP                                                        X
      CALL DACON(1,2,4,5,6,0.,0.,0.,0.,0.)                              X
      PAUSE 7                                                           X
  102 IF(SENSE SWITCH 3) 103,113                                        T2
  103 TYPE 510,C(12),(C(I),I=15,35),AB,AC,AD,CYB,CYC,CYD,W,YOML,VREC,MO T2
  510 FORMAT(/$1/$F12.6/6F12.6/5F12.6/6F12.6/4F12.6/6F12.6/3F12.6/I3)   T2
  113 IF(SENSE SWITCH 1) 300,114                                        X
C     SENSE SWITCH 1 SET TO ALTER PROGRAM PARAMETERS AS FOLLOWS -
C     TO ALTER C(L) S SW SEQUENCE 1S,2R
C     TO RESTART 1S,2S-3R
C     TO CHANGE OUTPUT MODE 1S,2S-3S-4R
C     TO CHANGE VARIABLES DISPLAYED 1S,2S-3S-4S,2R
C     TO SELECT AND TYPE MEMBERS OF C(L) ARRAY 1S,2S-3S-4S,2S
C     OPTIONAL OUTPUT NUMBER 1
  114 IF(MO-2) 115,115,425                                              X
C     PLOTTER AXES
  115 IF(K2-7) 116,117,116                                              X
  116 CALL XYAXES(0.,0.)                                                X
      MN=1                                                              X
      GO TO 120                                                         X
  117 MN=2                                                              X
  118 DO 119 I=1,MN                                                     X
  119 CALL XYAXES(0.,10.-10.*I/MN)                                      X
  120 CONTINUE                                                          X
C     OSCILLOSCOPE AXES (D-A CHANNEL OUTPUT)
  416 XA=0.                                                             X
      DO 420, I=1,200                                                   X
      CALL DACON(4,5,6,0.,0.,XA)                                        X
      XA=XA+.05                                                         X
  420 CONTINUE                                                          X
      YA=0.                                                             X
      DO 425 I=1,100                                                    X
      CALL DACON(4,5,6,YA,YA,0.)                                        X
      YA=YA+.1                                                          X
  425 CONTINUE                                                          X
      J=0                                                               X
      N=0                                                               X
C     INITIALIZATION OF VARIABLES
      VB=AB*(CYB-YINIT)
      VC=AC*(CYC-YINIT)
      VD=AD*(CYD+YINIT)
      SENSE LIGHT 0
      Y(1)=YINIT
      Y(2)=0.
      Z(1)=0.
      Z(2)=0.
      X=0.
      T=0.
      WK=386.4/W
      F=.5*F1
      H=H1
      PDEL=PDEL1
C     FOR IDP START SET SENSE SWITCHES AS FOLLOWS - 4S,4R-1S
      IF(SENSE SWITCH 4) 126,128
  126 PAUSE 15
      IF(SENSE SWITCH 4) 128,175
  128 PB1=PBINIT
      PB=PB1
      PC=PCINT
      PD=PDEL
      IF(MO-2) 352,352,354                                              R
  129 Y0=Y(1)
      B0=PB1*(CYB-Y0)**G4
      C0=PC1*(CYC-Y0)**G1
      D0=PDEL*(CYD+YEXH)**G2
      PNB=PATM+1.
      M=1
C     COMPRESSION STROKE BEGINS
  130 CONTINUE
      YB=CYB-Y(1)
      YC=CYC-Y(1)
      YD=CYD+Y(1)
  140 IF(SENSE SWITCH 1) 301,142                                        X
  142 IF(PB-PBREF) 144,144,143
  143 JB=1
      SENSE LIGHT 6
      GO TO 148
  144 JB=2
      IF(SENSE LIGHT 6) 145,148
  145 M=1
C     S SW 3 SET FOR TYPEOUTS T2
      IF(SENSE SWITCH 3) 146,148                                        T2
  146 TYPE 525, PB,Y(1)                                                 T2
  525 FORMAT(/$PB=PBREF,Y$2F10.4)                                       T2
  148 IF(PC-PCINT) 150,150,149
  149 SENSE LIGHT 1
      JC=2
      GO TO 154
  150 JC=1
      IF(SENSE LIGHT 1) 151,154
  151 YCINT=Y(1)
      M=1
      SENSE LIGHT 4
      IF(SENSE SWITCH 3) 152,154                                        T2
  152 TYPE 526, Y(1),PB,PC,PD                                           T2
  526 FORMAT(/$COMP INL $4F10.4)                                        T2
  154 IF(Y(1)-YEXH) 156,156,155
  155 SENSE LIGHT 2
      JD=1
      GO TO 160
  156 JD=2
      IF(SENSE LIGHT 2) 157,160
  157 M=1
      IF(SENSE SWITCH 3) 158,160                                        T2
  158 TYPE 536, Y(1),PB,PC,PD                                           T2
  536 FORMAT(/$EX CL $4F10.4)                                           T2
  160 IF(PD-600.) 161,165,165                                           VS
  161 SENSE LIGHT 15                                                    VS
      IF(PB-600.) 163,162,162                                           VS
  162 SENSE LIGHT 16                                                    VS
      GO TO 167                                                         VS
  163 IF(SENSE LIGHT 16) 164,167                                        VS
  164 M=1                                                               VS
      H=H1                                                              VS
      GO TO 167                                                         VS
  165 IF(SENSE LIGHT 15) 166,167                                        VS
  166 M=1                                                               VS
      H=H1*.5                                                           VS
  167 CALL INTRKPMC(M,JB,JC,JD)
C     S SW 4 SET FOR TYPEOUTS T3
      IF(SENSE SWITCH 4) 168,170                                        T3
  168 TYPE 538,X,Y,Z(2),PB,PC,PD,H                                      T3
  538 FORMAT(/$C/ $F11.6,2F9.3,F10.1,3F9.3,F10.6)                       T3
  170 CONTINUE
  171 VB=AB*YB
      VC=AC*YC
      VD=AD*YD
C     OPTIONAL OUTPUT NUMBER 2
      GO TO 370                                                         R
  172 IF(Y(2)) 130,130,173
C     COMPRESSION STROKE ENDS
  173 IF(SENSE SWITCH 2) 174,176                                        T1
C     S SW 2 SET FOR TYPEOUTS T1
  174 TYPE 540,Y                                                        T1
  540 FORMAT(/$IDP$2F10.4)                                              T1
  176 IF(SENSE LIGHT 4) 177,175
  175 YS=3.9
      SENSE LIGHT 10
      XMOLD=PDEL1*VREC/(TAMB*96.*12.)
      TOLD=TAMB
      PERIOD=1.8*X
      GO TO 178
  177 YS=YCINT-Y(1)
  178 IF(SENSE SWITCH 1) 302,180                                        X
C     POWER STROKE INITIALIZATION
  180 Y0=Y(1)
      XMDEL=2.*XK1*YS
      WDEL=XMDEL/PERIOD
      PB1=PB
      PC1=PC
      PD1=PD
      Y00=Y0
      M=1
      F=.5*F1
      H=H1                                                              VS
      IF(SENSE LIGHT 10) 1802,1803
 1802 IF(Y(1)-.327)182,182,181
 1803 IF(Y(1)-.7874) 182,182,181
  181 F=0.
  182 IF(F) 110,1825,184
 1825 CONTINUE
  183 IF(PD-PDMAX) 1835,187,1865
 1835 PDM=PD1
      F=.5*F1
      GO TO 189
  184 IF(PD-PDMAX) 1845,1875,1875
 1845 F2=PDMAX*Y0*(1.-PD1/PDMAX)/(G3*XK5)
      IF(F-F2) 186,187,188
  186 PDM=PD1+(F*G3*XK5/Y0)
      GO TO 189
 1865 IF(MO-2) 187,187,240                                              R
  187 PDM=PDMAX
      GO TO 189
 1875 PDM=PDMAX
      Y00=Y0+(F*XK5/PDM)
      GO TO 189
  188 PDM=PDMAX
      Y00=Y0+((F*XK5-Y0*(PDM-PD1)/G3)/PDM)
  189 TDEL=TAMB+(F1*XK2/XMDEL)
      XMNEW=XMOLD+XMDEL
      TNEW=(XMOLD*TOLD+XMDEL*TDEL)/XMNEW
      PMEAN=.99*XMNEW*TNEW*96.*12./VREC
 1891 IF(PMEAN-30.) 1892,1893,1893
 1892 DP=PMEAN-PATM
      WMEAN=(.000171938+DP*(.917949-DP*(.076107-.002597*DP)))/SQRT(TNEW)
      GO TO 1894
 1893 WMEAN=.1575*PMEAN/SQRT(TNEW)
 1894 XM=XMNEW-WMEAN*PERIOD
      P=XM*TNEW*96.*12./VREC
      IF(ABS(P-PMEAN)-.1) 1897,1897,1895
 1895 PDIF=PMEAN-P
      PMEAN=.75*PMEAN+.25*P
      IF(SENSE SWITCH 4) 1896,1891                                      T2
 1896 TYPE 550,PDIF                                                     T2
  550 FORMAT(F12.6)                                                     T2
      GO TO 1891                                                        T2
 1897 PDEL=PMEAN
      PINL=1.13*PDEL
      XMOLD=XM
      TOLD=TNEW
      IF(SENSE SWITCH 2) 1898,190                                       T1
 1898 TYPE 546,PD1,PDM,PB1,Y0,Y00,TDEL,PDEL                             T1
  546 FORMAT(/$2/$7F10.4)                                               T1
      GHP=XK4*WMEAN*TNEW*(1.-(PATM/PDEL)**(1.-(1./G3)))
      SFC=F1*.0036/(PERIOD*GHP)
      IF(SENSE SWITCH 3) 1899,190                                       T2
 1899 TYPE 551,WDEL,WMEAN,TNEW,PINL,GHP,SFC                             T2
  551 FORMAT(/$3/ $2F10.6,4F12.4)                                       T2
C     OPTIONAL OUTPUT NUMBER 3
  190 IF(MO-2) 495,468,495                                              X
C     OSCILLOSCOPE DISPLAY OF DIESEL CONSTANT VOLUME COMBUSTION
C     (D-A OUTPUT)
  468 IF(K5-8) 495,469,495                                              X
  469 IF(K3-3) 480,470,480                                              X
  470 NN=(PDM-PD1)/25.                                                  X
      DO 475, I=1,NN                                                    X
      SC(K3)=SC(K3)+.125                                                X
  475 CALL DACON(4,6,SC(K3),SC(K5))                                     X
  480 IF(K4-3) 495,485,495                                              X
  485 NN=(PDM-PD1)/25.                                                  X
      DO 490, I=1,NN                                                    X
      SC(K4)=SC(K4)+.125                                                X
  490 CALL DACON(5,6,SC(K4),SC(K5))                                     X
  495 CONTINUE                                                          X
      SENSE LIGHT 24                                                    X
      B0=PB1*(CYB-Y0)**G5
      C0=PC1*(CYC-Y0)**G1
      D0=PDM*(CYD+Y00)**G3
      PNB=PATM-1.
C     POWER STROKE BEGINS
  185 JB=3
      YB=CYB-Y(1)
      YC=CYC-Y(1)
      YD=CYD+Y(1)
  191 IF(SENSE SWITCH 1) 303,197                                        X
  197 IF(Y(1)-Y00) 198,199,199
  198 JD=3
      SENSE LIGHT 8
      GO TO 201
  199 JD=4
      IF(SENSE LIGHT 8) 200,201
  200 M=1
      H=H1*.5                                                           VS
  201 IF(PD-600.) 203,202,202                                           VS
  202 SENSE LIGHT 13                                                    VS
      GO TO 206                                                         VS
  203 IF(PB-600.) 2035,2055,2055                                        VS
 2035 IF(SENSE LIGHT 13) 204,205                                        VS
  204 M=1                                                               VS
      H=H1                                                              VS
  205 SENSE LIGHT 14                                                    VS
      GO TO 206                                                         VS
 2055 IF(SENSE LIGHT 14) 2056,206                                       VS
 2056 M=1                                                               VS
      H=H1*.5                                                           VS
  206 IF(PC-PINL) 207,208,208
  207 SENSE LIGHT 7
      JC=2
      GO TO 210
  208 JC=3
      IF(SENSE LIGHT 7) 209,210
  209 M=1
      IF(SENSE SWITCH 3) 212,210                                        T2
  212 TYPE 561,Y(1),PB,PC,PD                                            T2
  561 FORMAT(/$COMP OUTL$4F10.4)                                        T2
  210 IF(Y(1)-YEXH) 211,215,215
  211 SENSE LIGHT 3
      GO TO 224
  215 IF(PD-PDEL) 218,218,216
  216 JD=5
      SENSE LIGHT 11
      IF(SENSE LIGHT 3) 217,224
  217 M=1
      PD01=PD
      IF(SENSE SWITCH 3) 220,224                                        T2
  220 TYPE 565, Y(1),PB,PC,PD                                           T2
  565 FORMAT(/$EX OP $4F10.4)                                           T2
      GO TO 224
  218 JD=1
      IF(SENSE LIGHT 11) 219,224
  219 M=1
  224 CALL INTRKPMC(M,JB,JC,JD)
C     OPTIONAL OUTPUT NUMBER 2
  226 VB=AB*YB
      VC=AC*YC
      VD=AD*YD
      GO TO 375                                                         R
  227 IF(SENSE SWITCH 4) 228,225                                        T3
  228 TYPE 560,X,Y,Z(2),PB,PC,PD,H                                      T3
  560 FORMAT(/$P/ $F11.6,2F9.3,F10.1,3F9.3,F10.6)                       T3
  225 IF(Y(2)) 229,229,185
  229 IF(SENSE SWITCH 2) 230,235                                        T1
  230 TYPE 575,Y,PB                                                     T1
  575 FORMAT(/$ODP$3F10.4)                                              T1
  235 PERIOD=X-T
      T=X
      MM=60./PERIOD
      TYPE 570,MM                                                       T1
  570 FORMAT(/I5$ RPM$)                                                 T1
  231 IF(Y(1)-YOML) 233,233,232
  232 TYPE 578
  578 FORMAT(/$PISTON BEYOND OML $)
      GO TO 129
  233 CONTINUE
      PB1=PB
      PC1=PC
C     SUBSECTION FOR UNMONITORED RUN (MO = 3 OR 4)
      IF(MO-2) 129,129,236                                              X
  236 N=N+1                                                             X
      IF(N-NC) 237,238,238                                              X
  237 IF(N-NUM) 129,238,238                                             X
C     AUTOMATIC TAPE READ-IN OF NEW PARAMETERS (UNMONITORED RUN)
  238 ACCEPT TAPE 518,NL,NUM,NC                                         X
  518 FORMAT(3I3)                                                       X
      TYPE 520,N                                                        X
  520 FORMAT(/$N =$I4)                                                  X
      DO 239, I=1,NL                                                    X
      ACCEPT TAPE 521,L,C(L)                                            X
  521 FORMAT(I3,F12.6)                                                  X
      TYPE 522,L,C(L)                                                   X
  522 FORMAT(/$L,C(L) $I3,F12.6)                                        X
  239 CONTINUE                                                          X
      IF(N-NUM) 129,109,109                                             X
  240 TYPE 580,PD1,PDMAX                                                X
  580 FORMAT(/$PD1 GREATER THAN PDMAX$2F10.4)                           X
  250 IF(NC-NUM) 251,109,109                                            X
  251 ACCEPT TAPE 518,NL,NUM,NC                                         X
      GO TO 250                                                         X
C     SUBSECTION TO ALTER PROGRAM PARAMETERS - BRANCH FROM SENSE
C     SWITCH 1
  300 ASSIGN 113 TO IJ                                                  X
      PAUSE 1                                                           X
      GO TO 304                                                         X
  301 ASSIGN 140 TO IJ                                                  X
      PAUSE 2                                                           X
      GO TO 304                                                         X
  302 ASSIGN 178 TO IJ                                                  X
      PAUSE 3                                                           X
      GO TO 304                                                         X
  303 ASSIGN 191 TO IJ                                                  X
      PAUSE 4                                                           X
  304 IF (SENSE SWITCH 2) 305,310                                       X
  305 IF (SENSE SWITCH 3) 306,110                                       X
  306 IF (SENSE SWITCH 4) 307,330                                       X
  307 PAUSE 8                                                           X
      IF (SENSE SWITCH 2) 340,350                                       X
C     ALTER C(L)
  310 TYPE 600                                                          X
  600 FORMAT(/$L,C(L)$/)                                                X
      ACCEPT 605,L,C(L)                                                 X
  605 FORMAT(I3,F12.6)                                                  X
      GO TO IJ                                                          X
C     CHANGE OUTPUT MODE
  330 TYPE 610                                                          X
  610 FORMAT(/$ENTER MO$/)                                              X
      ACCEPT 615,MO                                                     X
  615 FORMAT(I3)                                                        X
      GO TO IJ                                                          X
C     CHANGE OUTPUT VARIABLES DISPLAYED
  350 TYPE 635                                                          X
  635 FORMAT(/$K1,K2,K3,K4,K5,$/)                                       X
      ACCEPT 640,K1,K2,K3,K4,K5                                         X
  640 FORMAT(5I3)                                                       X
      IF(MO-2) 353,353,351                                              X
  351 GO TO IJ                                                          X
  352 ASSIGN 129 TO IJ                                                  X
      GO TO 353                                                         X
C     TYPE C(L1) TO C(L2)
  340 TYPE 620                                                          X
  620 FORMAT(/$L1,L2$/)                                                 X
      ACCEPT 625,L1,L2                                                  X
  625 FORMAT(2I3)                                                       X
      TYPE 630,(C(I),I=L1,L2)                                           X
  630 FORMAT((6F11.5))                                                  X
      GO TO IJ                                                          X
C     FOR PROGRAM INITIALIZATION
  354 ASSIGN 129 TO IJ                                                  X
      MN=1                                                              X
  353 CALL PENUP                                                        X
      CSM(K2)=CS(K2)*MN                                                 X
      TYPE 606,MN,CSM(K2)                                               X
  606 FORMAT(/$MN,CSM $I2,F9.2)                                         X
      NO=0                                                              X
      AX=0.                                                             X
      IF(MO-2) 355,356,356                                              X
  355 BX=(10.-10.*NO/MN)*CSM(K2)                                        X
      GO TO 357                                                         X
  356 BX=0.                                                             X
  357 XSCALE=CS(K1)                                                     X
      YSCALE=CSM(K2)                                                    X
      XFIRST=C(K1)                                                      X
      YFIRST=BX+C(K2)                                                   X
      CALL SETPEN(XFIRST,YFIRST,0.,0.,XSCALE,YSCALE)                    X
      CALL PENDOWN                                                      X
      GO TO IJ                                                          X
C     COMMON OUTPUT SECTION FROM OPTIONAL OUTPUT NUMBER 2
C     OUTPUT 1- PLOTTER AND OSCILLOSCOPE, 2- OSCILLOSCOPE, 3- TAPE
C     FROM COMPRESSION STROKE
  370 ASSIGN 172 TO IK                                                  X
      GO TO 380                                                         X
C     FROM POWER STROKE
  375 ASSIGN 227 TO IK                                                  X
  380 DO 381,I=1,12                                                     X
  381 SC(I)=C(I)*.5/CS(I)                                               X
      J=J+1                                                             R
      IF(SENSE LIGHT 24) 382,383                                        X
  382 CALL PENDOWN                                                      X
  383 IF(MO-2) 390,385,395                                              X
  385 CALL DACON(1,2,4,5,SC(K1),SC(K2),SC(K3),SC(K4))                   X
      GO TO IK                                                          X
  390 CALL TIMEPLOT(C(K1),BX+C(K2),XSCALE,YSCALE,XFIRST,YFIRST,MN,NO,AX,X
     1 BX)                                                              X
      CALL DACON(4,5,6,SC(K3),SC(K4),SC(K5))                            X
      GO TO IK                                                          X
  395 IF(MO-3) 398,396,400                                              X
  396 IF(J-JJ) 398,397,397                                              X
  397 PUNCH TAPE 650,PB,PC,PD,X,Y,Z(2)                                  X
  650 FORMAT(3F8.3,2F7.5,F8.3,F8.1)                                     X
      JJ=J+J1                                                           X
  398 GO TO IK                                                          X
  400 IF(N-N1) 385,385,401                                              X
  401 IF(N-N2) 402,403,403                                              X
  402 CALL PENUP                                                        X
      GO TO IK                                                          X
  403 SENSE LIGHT 24                                                    X
      GO TO IK                                                          X
      END
