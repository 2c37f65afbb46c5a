* MATH.S -- THE FORTRAN II LIBRARY FUNCTIONS AND ** (230SYS), ON THE RUN-TIME'S POPS.
*
* EXAMPLE:  Z = SQRT(A(4))  COMPILES TO  LDX =4; FFA A-2,2; BRM* TV(SQRT); STD Z.
*     SQRT TAKES ITS ARGUMENT THROUGH 201SYS / FSD / 202SYS (FORTRAN2.MD 5.3) AND RETURNS
*     THE VALUE IN A:B; SQRT OF 4.0 GIVES A=20000000 B=00000002.
*
* EVERY FUNCTION IS THE SEQUENCE OF POPS OF ITS TWIN IN FORTRAN/FLOAT39.CPP (SAME
* CONSTANT WORDS, SAME ORDER OF OPERATIONS), SO BOTH GIVE THE SAME BITS:
*   SQRT  M*2**2K, Y = A+B*M, 3 NEWTON STEPS, ONE LAST-BIT CORRECTION.
*   EXP   N = NEAREST(X*LOG2 E), R = (X-N*LN2HI)-N*LN2LO, TAYLOR TO R**12, TIMES 2**N.
*   ALOG  M IN (.707,1.414), Z = (M-1)/(M+1), 2Z(1+W/3+..+W**8/17), + E*LN 2.
*   SIN, COS  N = NEAREST(X*2/PI), R = X-N*PI/2 IN 3 PARTS, QUADRANT, TAYLOR.
*   ATAN  1/X ABOVE 1, (X*SQRT3-1)/(X+SQRT3) ABOVE TAN 15 DEG, SERIES TO X**21.
*   **    EXP(Y*ALOG(X)) (230SYS); INTEGER**INTEGER ROUNDED TO THE NEAREST INTEGER.
* ENTRIES WITH AND WITHOUT F: SQRT EXP ALOG ELOG SIN COS ATAN ABS IABS FLOAT IFIX INT
* MOD SIGN ISIGN (FORTRAN2.MD 3.8).
*
* KNOWN INACCURACIES: THE ALGORITHMS ARE OURS, NOT DIGITEK'S (THE 1965 DECKS WERE NOT
* DISASSEMBLED); SQRT OF A NEGATIVE AND ALOG OF X <= 0 SET THE INDICATOR (017); SIN AND
* COS GIVE 0 AND SET IT FOR ABS(X) >= 2**22; ALL FUNCTIONS ARE ONE UNIT, NOT ONE DECK
* EACH. ACCURACY: README.MD.
         IDENT  MATH
         DEF    SQRT,SQRTF,EXP,EXPF,ALOG,ALOGF,ELOG,ELOGF,SIN,SINF,COS,COSF
         DEF    ATAN,ATANF,ABS,ABSF,IABS,IABSF,FLOAT,FLOATF,IFIX,IFIXF,INT,INTF
         DEF    MOD,MODF,SIGN,SIGNF,ISIGN,ISIGNF,POWER
XSD      POPD   0100
FSD      POPD   0101
XST      POPD   0104
STD      POPD   0107
LTF      POPD   0122
LTX      POPD   0123
LDP      POPD   0125
FLA      POPD   0131
FLS      POPD   0135
FLM      POPD   0141
FLD      POPD   0145
FLN      POPD   0147
XMP      POPD   0140
XDV      POPD   0144
* ------------------------------------------------------------ ENTRIES
SQRT     DATA   0
         BRM    ARG1
         BRM    SQRT0
         BRR    SQRT
SQRTF    EQU    SQRT
EXP      DATA   0
         BRM    ARG1
         BRM    EXP0
         BRR    EXP
EXPF     EQU    EXP
ALOG     DATA   0
         BRM    ARG1
         BRM    LOG0
         BRR    ALOG
ALOGF    EQU    ALOG
ELOG     EQU    ALOG
ELOGF    EQU    ALOG
SIN      DATA   0
         BRM    ARG1
         CLA
         STA    SCQ
         LDA    ARGH
         BRM    SC0
         BRR    SIN
SINF     EQU    SIN
COS      DATA   0
         BRM    ARG1
         LDA    K1
         STA    SCQ
         LDA    ARGH
         BRM    SC0
         BRR    COS
COSF     EQU    COS
ATAN     DATA   0
         BRM    ARG1
         BRM    AT0
         BRR    ATAN
ATANF    EQU    ATAN
ABS      DATA   0
         BRM    ARG1
         SKA    K4000000
         FLN    0
         BRR    ABS
ABSF     EQU    ABS
FLOAT    DATA   0
         BRM*   0201
         XSD    ARG
         BRM*   0202
         LTF*   ARG
         BRR    FLOAT
FLOATF   EQU    FLOAT
IFIX     DATA   0
         BRM    ARG1
         XST    IRES
         LDA    IRES
         BRR    IFIX
IFIXF    EQU    IFIX
INT      EQU    IFIX
INTF     EQU    IFIX
IABS     DATA   0
         BRM*   0201
         XSD    ARG
         BRM*   0202
         LDA*   ARG
         SKA    K4000000
         CNA
         BRR    IABS
IABSF    EQU    IABS
* MOD(I,J) = I - (I/J)*J  (XDV TRUNCATES; J = 0 SETS THE INDICATOR AND GIVES I)
MOD      DATA   0
         BRM*   0201
         XSD    ARG
         XSD    ARG2
         BRM*   0202
         LDA*   ARG
         XDV*   ARG2
         XMP*   ARG2
         STA    IRES
         LDA*   ARG
         SUB    IRES
         BRR    MOD
MODF     EQU    MOD
* SIGN(A,B) = ABS(A) WITH THE SIGN OF B
SIGN     DATA   0
         BRM*   0201
         FSD    ARG
         FSD    ARG2
         BRM*   0202
         LDA    ARG2
         ADD    K1
         STA    T1
         LDP*   ARG
         SKA    K4000000
         FLN    0
         SKN*   T1
         BRR    SIGN
         FLN    0
         BRR    SIGN
SIGNF    EQU    SIGN
ISIGN    DATA   0
         BRM*   0201
         XSD    ARG
         XSD    ARG2
         BRM*   0202
         LDA*   ARG
         SKA    K4000000
         CNA
         STA    IRES
         LDA*   ARG2
         SKA    K4000000
         BRU    IS1
         LDA    IRES
         BRR    ISIGN
IS1      LDA    IRES
         CNA
         BRR    ISIGN
ISIGNF   EQU    ISIGN
* ARG1: ONE REAL ARGUMENT INTO A:B (201SYS, FSD, 202SYS, LDP*); ARGH = ITS HIGH WORD.
ARG1     DATA   0
         BRM*   0201
         FSD    ARG
         BRM*   0202
         LDP*   ARG
         STA    ARGH
         BRR    ARG1
* ------------------------------------------------------------ SQRT
SQRT0    DATA   0
         SKE    K0
         BRU    SQ1
         BRR    SQRT0
SQ1      SKA    K4000000
         BRU    SQ2
         BRU    SQ3
SQ2      STA    T1
         LDA    K1
         STA    017
         LDA    T1
         FLN    0
SQ3      STE
         STX    SQE
         STD    SQM
         LDA    SQE
         SKA    K1
         BRU    SQODD
         BRU    SQ4
SQODD    ADD    K1
         STA    SQE
         LDA    KM1
         STA    SCN
         LDP    SQM
         BRM    SCALE
         STD    SQM
SQ4      LDP    SQB
         FLM    SQM
         FLA    SQA
         STD    SQY
         LDA    KM1
         STA    SCN
         LDX    KM3
SQL      LDP    SQM
         FLD    SQY
         FLA    SQY
         BRM    SCALE
         STD    SQY
         BRX    SQL
* THE LAST BIT: UP = Y + 2**(EY-38); Y = UP UNLESS M < UP*UP
         LDB    SQY
         STE
         CXA
         SUB    K45
         STA    SCN
         LDP    HALF
         BRM    SCALE
         FLA    SQY
         STD    SQU
         FLM    SQU
         STD    T2
         LDP    SQM
         FLS    T2
         SKA    K4000000
         BRU    SQ5
         LDP    SQU
         STD    SQY
SQ5      LDA    SQE
         RSH    1
         STA    SCN
         LDP    SQY
         BRM    SCALE
         BRR    SQRT0
* ------------------------------------------------------------ EXP
EXP0     DATA   0
         SKE    K0
         BRU    EX1
         LDP    ONE
         BRR    EXP0
EX1      STD    EXX
         STE
         CXA
         SKG    K10
         BRU    EX3
         LDA    EXX+1
         SKA    K4000000
         BRU    EXZ
         LDA    K1
         STA    017
         LDA    K3777777
         LDB    K7777737
         BRR    EXP0
EXZ      CLA
         CLB
         BRR    EXP0
EX3      LDP    EXX
         FLM    LOG2E
         BRM    NEAR
         STA    EXN
         STA    SCN
         LTF    EXN
         STD    EXFN
         FLM    LN2HI
         STD    T2
         LDP    EXX
         FLS    T2
         STD    T4
         LDP    EXFN
         FLM    LN2LO
         STD    T2
         LDP    T4
         FLS    T2
         STD    EXR
         LDP    EXPT
         LDX    KM14
EXL      FLM    EXR
         FLA    EXPT+26,2
         BRX    EXL
         BRM    SCALE
         BRR    EXP0
* ------------------------------------------------------------ ALOG
LOG0     DATA   0
         SKE    K0
         BRU    LG1
         BRU    LGBAD
LG1      SKA    K4000000
         BRU    LGBAD
         BRU    LG2
LGBAD    LDA    K1
         STA    017
         LDA    K4000000
         LDB    K1377
         BRR    LOG0
LG2      STE
         STX    LGE
         STD    LGM
         FLS    SQRTH
         SKA    K4000000
         BRU    LG3
         BRU    LG4
LG3      LDA    K1
         STA    SCN
         LDP    LGM
         BRM    SCALE
         STD    LGM
         LDA    LGE
         SUB    K1
         STA    LGE
LG4      LDP    LGM
         FLA    ONE
         STD    T2
         LDP    LGM
         FLS    ONE
         FLD    T2
         STD    LGZ
         FLM    LGZ
         STD    LGW
         LDP    LOGT
         LDX    KM10
LGL      FLM    LGW
         FLA    LOGT+18,2
         BRX    LGL
         FLM    LGZ
         STD    T2
         LDA    K1
         STA    SCN
         LDP    T2
         BRM    SCALE
         STD    LGLN
         LTF    LGE
         STD    LGFE
         FLM    LN2LO
         FLA    LGLN
         STD    T2
         LDP    LGFE
         FLM    LN2HI
         FLA    T2
         BRR    LOG0
* ------------------------------------------------------------ SIN, COS
* SC0: A:B = X, SCQ = 0 (SIN) OR 1 (COS).
SC0      DATA   0
         STD    SCX
         SKE    K0
         BRU    SC1
         BRU    SC2
SC1      STE
         CXA
         SKG    K26
         BRU    SC2
         LDA    K1
         STA    017
         CLA
         CLB
         BRR    SC0
SC2      LDP    SCX
         FLM    TWOPI
         BRM    NEAR
         STA    SCNN
         LTF    SCNN
         STD    SCFN
         FLM    HP1
         STD    T2
         LDP    SCX
         FLS    T2
         STD    T4
         LDP    SCFN
         FLM    HP2
         STD    T2
         LDP    T4
         FLS    T2
         STD    T4
         LDP    SCFN
         FLM    HP3
         STD    T2
         LDP    T4
         FLS    T2
         STD    SCR
         FLM    SCR
         STD    SCW
         LDA    SCNN
         ADD    SCQ
         ETR    K3
         STA    SCQQ
         SKA    K1
         BRU    SCCOS
         LDP    SINT
         LDX    KM7
SSL      FLM    SCW
         FLA    SINT+16,2
         BRX    SSL
         FLM    SCR
         BRU    SC3
SCCOS    LDP    COST
         LDX    KM10
SCL      FLM    SCW
         FLA    COST+18,2
         BRX    SCL
SC3      STD    T2
         LDA    SCQQ
         SKA    K2
         BRU    SCNEG
         LDP    T2
         BRR    SC0
SCNEG    LDP    T2
         FLN    0
         BRR    SC0
* ------------------------------------------------------------ ATAN
AT0      DATA   0
         SKE    K0
         BRU    AT1
         BRR    AT0
AT1      STA    ATS
         SKA    K4000000
         FLN    0
         STD    ATA
         CLA
         STA    ATI
         STA    ATH
         LDP    ONE
         FLS    ATA
         SKA    K4000000
         BRU    AT2
         BRU    AT3
AT2      LDA    K1
         STA    ATI
         LDP    ONE
         FLD    ATA
         STD    ATA
AT3      LDP    TAN15
         FLS    ATA
         SKA    K4000000
         BRU    AT4
         BRU    AT5
AT4      LDA    K1
         STA    ATH
         LDP    ATA
         FLA    SQRT3
         STD    T2
         LDP    ATA
         FLM    SQRT3
         FLS    ONE
         FLD    T2
         STD    ATA
AT5      LDP    ATA
         FLM    ATA
         STD    ATW
         LDP    ATNT
         LDX    KM12
ATL      FLM    ATW
         FLA    ATNT+22,2
         BRX    ATL
         FLM    ATA
         STD    T2
         LDA    ATH
         SKE    K0
         BRU    AT5A
         BRU    AT6
AT5A     LDP    PI6
         FLA    T2
         STD    T2
AT6      LDA    ATI
         SKE    K0
         BRU    AT7
         LDP    T2
         BRU    AT8
AT7      LDP    PI2
         FLS    T2
AT8      SKN    ATS
         BRR    AT0
         FLN    0
         BRR    AT0
* ------------------------------------------------------------ ** (230SYS)
* FFA/XFA X; FNA/XNA Y; BRM* 0230. BOTH INTEGER: A = NEAREST INTEGER OF THE REAL RESULT.
POWER    DATA   0
         BRM*   0201
         LDA    071
         STA    PWP
         LDA*   PWP
         STA    PW0
         MIN    PWP
         LDA*   PWP
         STA    PW1
         LDA    015
         STA    016
         BRM*   0202
         LDA    PW0
         ETR    K37777
         STA    PWA
         LDA    PW0
         SKA    K1000000
         BRU    PW2
         LTF*   PWA
         BRU    PW3
PW2      LDP*   PWA
PW3      STD    PWX
         LDA    PW1
         ETR    K37777
         STA    PWA
         LDA    PW1
         SKA    K1000000
         BRU    PW4
         LTF*   PWA
         BRU    PW5
PW4      LDP*   PWA
PW5      STD    PWY
         LDA    PWX+1
         SKE    K0
         BRU    PW7
         LDA    PWY+1
         SKE    K0
         BRU    PW6
         BRU    PWOV
PW6      SKA    K4000000
         BRU    PWOV
         CLA
         CLB
         BRU    PW8
PWOV     LDA    K1
         STA    017
         LDA    K3777777
         LDB    K7777737
         BRU    PW8
PW7      LDP    PWX
         BRM    LOG0
         FLM    PWY
         BRM    EXP0
PW8      STD    T2
         LDA    PW0
         MRG    PW1
         SKA    K1000000
         BRU    PW9
         LDP    T2
         BRM    NEAR
         BRR    POWER
PW9      LDP    T2
         BRR    POWER
* ------------------------------------------------------------ HELPERS
* NEAR: A = FIX(A:B +- 0.5), THE NEAREST INTEGER (HALVES AWAY FROM ZERO).
NEAR     DATA   0
         SKA    K4000000
         BRU    NR1
         FLA    HALF
         BRU    NR2
NR1      FLS    HALF
NR2      XST    NRN
         LDA    NRN
         BRR    NEAR
* SCALE: A:B = A:B * 2**SCN BY EXPONENT ARITHMETIC (FLOAT39 SCALE); X KEPT.
SCALE    DATA   0
         SKE    K0
         BRU    SL1
         BRR    SCALE
SL1      STX    SLX
         STA    SLA
         STE
         CXA
         ADD    SCN
         STA    SLE
         SKG    K377
         BRU    SL2
         LDA    K1
         STA    017
         LDX    SLX
         LDA    SLA
         SKA    K4000000
         BRU    SLOVN
         LDA    K3777777
         LDB    K7777737
         BRR    SCALE
SLOVN    LDA    K4000000
         LDB    K1377
         BRR    SCALE
SL2      SKG    KM401
         BRU    SLZ
         LDX    SLE
         LDA    SLA
         LDE
         LDX    SLX
         BRR    SCALE
SLZ      LDX    SLX
         CLA
         CLB
         BRR    SCALE
* ------------------------------------------------------------ CONSTANTS (FLOAT39_CONSTANTS.INC)
HALF     DATA   00,020000000
ONE      DATA   01,020000000
SQA      DATA   052525777,026525252
SQB      DATA   025252000,025252525
LOG2E    DATA   045127001,027052435
LN2HI    DATA   00,026134413
LN2LO    DATA   067465751,037372163
SQRTH    DATA   046376000,026501171
TWOPI    DATA   055623000,024276301
HP1      DATA   01,031103755
HP2      DATA   0751,024210264
HP3      DATA   030630721,030215142
TAN15    DATA   036475777,021114121
SQRT3    DATA   050260001,033554753
PI6      DATA   070132000,020602510
PI2      DATA   024210001,031103755
* TABLES, HIGHEST COEFFICIENT FIRST
EXPT     DATA   057761744,021735543
         DATA   047752747,032714425
         DATA   067361753,022374476
         DATA   045255756,027073616
         DATA   032003761,032003200
         DATA   032003764,032003200
         DATA   026602767,026602660
         DATA   021042772,021042104
         DATA   025252774,025252525
         DATA   025252776,025252525
         DATA   00,020000000
         DATA   01,020000000
         DATA   01,020000000
LOGT     DATA   036074774,036074170
         DATA   021042775,021042104
         DATA   023542775,023542354
         DATA   064272775,027213505
         DATA   034343775,034343434
         DATA   022222776,022222222
         DATA   031463776,031463146
         DATA   025252777,025252525
         DATA   01,020000000
SINT     DATA   030631730,045060060
         DATA   023520740,026044430
         DATA   030026747,045063352
         DATA   045255756,027073616
         DATA   045775764,045774577
         DATA   021042772,021042104
         DATA   052526776,052525252
         DATA   01,020000000
COST     DATA   047147724,032717717
         DATA   027200734,046615055
         DATA   057761744,021735543
         DATA   010417753,055403301
         DATA   032003761,032003200
         DATA   051176767,051175117
         DATA   025252774,025252525
         DATA   00,060000000
         DATA   01,020000000
ATNT     DATA   030303774,030303030
         DATA   03275774,045032745
         DATA   036074774,036074170
         DATA   056736775,056735673
         DATA   023542775,023542354
         DATA   013506775,050564272
         DATA   034343775,034343434
         DATA   055556776,055555555
         DATA   031463776,031463146
         DATA   052526777,052525252
         DATA   01,020000000
* ------------------------------------------------------------ WORKING CELLS
ARG      BSS    2
ARG2     BSS    2
ARGH     DATA   0
IRES     DATA   0
SCN      DATA   0
SLX      DATA   0
SLA      DATA   0
SLE      DATA   0
NRN      DATA   0
T1       DATA   0
T2       BSS    2
T4       BSS    2
SQE      DATA   0
SQM      BSS    2
SQY      BSS    2
SQU      BSS    2
EXX      BSS    2
EXN      DATA   0
EXFN     BSS    2
EXR      BSS    2
LGE      DATA   0
LGM      BSS    2
LGZ      BSS    2
LGW      BSS    2
LGLN     BSS    2
LGFE     BSS    2
SCQ      DATA   0
SCQQ     DATA   0
SCNN     DATA   0
SCX      BSS    2
SCFN     BSS    2
SCR      BSS    2
SCW      BSS    2
ATS      DATA   0
ATI      DATA   0
ATH      DATA   0
ATA      BSS    2
ATW      BSS    2
PWP      DATA   0
PW0      DATA   0
PW1      DATA   0
PWA      DATA   0
PWX      BSS    2
PWY      BSS    2
* ------------------------------------------------------------ CONSTANTS (NO LITERAL POOL:
* IT WOULD FOLLOW THE LAST, ABSOLUTE, SECTION)
K0       DATA   0
K1       DATA   1
K10      DATA   8
K1000000 DATA   01000000
K1377    DATA   01377
K2       DATA   2
K26      DATA   22
K3       DATA   3
K377     DATA   255
K37777   DATA   037777
K3777777 DATA   037777777
K4000000 DATA   040000000
K45      DATA   37
K7777737 DATA   077777377
KM1      DATA   -1
KM10     DATA   -8
KM12     DATA   -10
KM14     DATA   -12
KM3      DATA   -3
KM401    DATA   -257
KM7      DATA   -7
* ------------------------------------------------------------ 230SYS SLOT
         AORG   0230
         BRU    POWER
         END
