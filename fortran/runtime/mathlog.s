* MATHLOG.S -- ALOG, ALOGF, ELOG, ELOGF; LOGCORE FOR 230SYS. FIXED POINT WITH MUL AND DIV
* (FORTRAN/FLOAT39.H): X = M*2**E; Y = M-1 OR 2M-1 (E-1), EXACT; Y NORMALISED (Y*2**K) SO
* THAT Z = Y/(2+Y) KEEPS 40 BITS HOWEVER NEAR 1 X IS: ZQ = Z*2**K BY TWO DIVS (FLD'S
* Q + (R-Q*ML)/MH); W = 32*Z*Z; T = S1*W/32 + ... BY HORNER (LEVELS 5, 4 SCALED WORDS,
* 3..1 PAIRS); LN M = (ZQ + ZQ*T)*2**(1-K); + E*LN2 AT THE SCALE OF E; ONE NOD.
* EXAMPLE: ALOG(1.0) = 0; ALOG(2.0) = 0.693147180559 (00000000 26134413), 0.5 UNITS OF
* BIT 39 LOW; ALOG(X <= 0) SETS THE INDICATOR (017) AND GIVES -5.8E76. ABOUT 4 MS A CALL.
*
* KNOWN INACCURACIES: THE ALGORITHM IS OURS, NOT DIGITEK'S (THE 1965 DECK WAS NOT
* DISASSEMBLED), SO ITS SIZE AND TIME DIFFER FROM THE MEMO'S MAP; IT IS STEP FOR STEP ITS
* TWIN IN FORTRAN/FLOAT39.CPP (SAME WORDS, SAME MULS, DIVS AND SHIFTS), WHICH
* TESTS/FORTRAN/RUNTIME_TEST.CPP CHECKS BIT FOR BIT. ACCURACY: README.MD.
         IDENT  ALOG
         DEF    ALOG,ALOGF,ELOG,ELOGF,LOGCORE
XSD      POPD   0100
FSD      POPD   0101
LDP      POPD   0125
ALOG     DATA   0
         BRM    ARG1
         BRM    LOGCORE
         BRR    ALOG
ALOGF    EQU    ALOG
ELOG     EQU    ALOG
ELOGF    EQU    ALOG
* ARG1: ONE REAL ARGUMENT INTO A:B (201SYS, FSD, 202SYS, LDP*); ARGH = ITS HIGH WORD.
ARG1     DATA   0
         BRM*   0201
         FSD    ARG
         BRM*   0202
         LDP*   ARG
         STA    ARGH
         BRR    ARG1
* ------------------------------------------------------------ ALOG
LOGCORE  DATA   0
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
         BRR    LOGCORE
* X = E, A:B = M*2**47; Y*2**47 = A:B - 2**47 (M > SQRT(1/2)) OR 2*(A:B - 2**46)
LG2      STE
         STX    LGE
         SKG    KSQH
         BRU    LG3
         EOR    K4000000
         BRU    LG4
LG3      SUB    K2000000
         LSH    1
         STA    YH
         LDA    LGE
         SUB    K1
         STA    LGE
         LDA    YH
LG4      STA    YH
         STB    YL
         SKE    K0
         BRU    LG5
         CBA
         SKE    K0
         BRU    LG5A
* Y = 0: LN M = 0
         STA    LMH
         STA    LML
         LDA    K1
         STA    LGK
         LDA    LGE
         SKE    K0
         BRU    LGCOMB
         CLB
         BRR    LOGCORE
LG5A     LDA    YH
* DH:DL = (2+Y)/4 (DL THE LOW WORD SHIFTED TO A POSITIVE ONE)
LG5      RSH    2
         ADD    K2000000
         STA    DH
         CBA
         CLB
         RCY    1
         STA    DL
         LDA    YH
         LDB    YL
         CLX
         NOD    48
         STA    YH
         STB    YL
         CXA
         CNA
         STA    LGK
         ADD    LGK
         SUB    K2
         STA    LGK2
* ZQ = (Y/4)/DH:DL = Q1 + Q2*2**-21
         LDA    YH
         LDB    YL
         RSH    2
         DIV    DH
         STA    Q1
         STB    T1
         MUL    DL
         STA    T2
         LDA    T1
         SUB    T2
         CLB
         RSH    2
         DIV    DH
         STA    Q2
* W = 32*Z*Z = ZQ*ZQ*2**(5-2K): Q1*Q1 + 2*Q1*Q2, SHIFTED
         LDA    Q1
         MUL    Q2
         STA    T1
         ADD    T1
         STA    T1
         LDA    Q1
         MUL    Q1
         STA    T2
         CBA
         CLB
         RCY    3
         ADD    T1
         CLB
         RSH    21
         ADD    T2
         LDX    LGK2
         RSH    0,2
         LSH    3
         STA    WH
         CBA
         CLB
         RCY    3
         STA    WL
* T: LEVELS 5, 4 SINGLE WORDS (*2**28, *2**23), 3 A PAIR, THEN 2, 1 AND T = W*V1
         LDA    WH
         MUL    KV5
         RSH    5
         ADD    KV4
         MUL    WH
         RSH    23
         ADD    KV3H
         STA    VH
         CBA
         CLB
         RCY    3
         ADD    KV3L
         STA    VL
         LDX    KM3
LGLP     LDA    VH
         MUL    WL
         STA    T1
         LDA    VL
         MUL    WH
         ADD    T1
         ADD    VLT+3,2
         STA    T1
         LDA    VH
         MUL    WH
         ADD    VHT+3,2
         STA    VH
         CBA
         CLB
         RCY    3
         ADD    T1
         STA    VL
         BRX    LGLP
* LN M * 2**(K-1) = ZQ + ZQ*T, A PAIR
         LDA    Q1
         MUL    VL
         STA    T1
         LDA    Q2
         MUL    VH
         ADD    T1
         ADD    Q2
         STA    T1
         LDA    Q1
         MUL    VH
         ADD    Q1
         STA    LMH
         CBA
         CLB
         RCY    3
         ADD    T1
         STA    LML
* E = 0: LN M WITH EXPONENT 1-K. ELSE EW = E*2**(23-B) (|E| < 2**(B-1)), E*LN2 + LN M
* AT THE SCALE 2**B (LN M SHIFTED RIGHT K+B-1), PAIRS ADDED WORD BY WORD
LGCOMB   LDA    LGE
         SKE    K0
         BRU    LGC1
         LDA    K1
         SUB    LGK
         STA    T1
         LDA    LML
         CLB
         RSH    21
         ADD    LMH
         LDX    T1
         BRU    LGNORM
LGC1     CLB
         LDX    K24
         NOD    48
         RSH    1
         STA    LGEW
         STX    LGB
         LDA    LGK
         ADD    LGB
         SUB    K1
         STA    T1
         LDA    LGEW
         MUL    KLN2L
         STA    T2
         LDA    LGEW
         MUL    KLN2H
         STA    T3
         CBA
         CLB
         RCY    3
         ADD    T2
         STA    T2
         LDA    LML
         CLB
         RSH    21
         ADD    LMH
         LDX    T1
         RSH    0,2
         STA    T1
         CBA
         CLB
         RCY    3
         ADD    T2
         STA    T2
         LDA    T1
         ADD    T3
         STA    T1
         LDA    T2
         CLB
         RSH    21
         ADD    T1
         LDX    LGB
* NORMALISE (FLOAT39.H), NO RANGE TO CHECK: -1.0 BECOMES -0.5 * 2
LGNORM   NOD    48
         SKE    K4000000
         BRU    LGN2
         SKB    K7777700
         BRU    LGN2
         BRX    *+1
         LDA    K6000000
LGN2     LDE
         ROV
         BRR    LOGCORE
* ------------------------------------------------------------ CONSTANTS AND CELLS
* FORTRAN/FLOAT39_CONSTANTS.INC KLOG* (TOOLS/REAL39_COEFFICIENTS.PY)
KSQH     DATA   026501171
KLN2H    DATA   026134414
KLN2L    DATA   077676435
KV5      DATA   031062707
KV4      DATA   034304050
KV3H     DATA   045
KV3L     DATA   074450345
VHT      DATA   03147,0252526,0
VLT      DATA   073145425,072525316,0
ARG      BSS    2
ARGH     DATA   0
LGE      DATA   0
LGK      DATA   0
LGK2     DATA   0
LGB      DATA   0
LGEW     DATA   0
YH       DATA   0
YL       DATA   0
DH       DATA   0
DL       DATA   0
Q1       DATA   0
Q2       DATA   0
WH       DATA   0
WL       DATA   0
VH       DATA   0
VL       DATA   0
LMH      DATA   0
LML      DATA   0
T1       DATA   0
T2       DATA   0
T3       DATA   0
K0       DATA   0
K1       DATA   1
K2       DATA   2
K24      DATA   24
K1377    DATA   01377
K2000000 DATA   020000000
K4000000 DATA   040000000
K6000000 DATA   060000000
K7777700 DATA   077777000
KM3      DATA   -3
         END
