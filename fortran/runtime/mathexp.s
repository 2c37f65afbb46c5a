* MATHEXP.S -- EXP, EXPF; EXPCORE (A:B IN, A:B OUT) FOR 230SYS. FIXED POINT WITH MUL
* (FORTRAN/FLOAT39.H): N = NEAREST(X*LOG2 E) FROM X'S HIGH WORD; R*2**47 = X*2**47 -
* N*LN2*2**47 MODULO 2**48 (EXACT ENOUGH: THE HIGH BITS CANCEL, SO NO CARRIES), AS A PAIR
* RH + RL*2**-21; EXP(R)/2 BY AN ECONOMIZED DEGREE-8 POLYNOMIAL (HORNER, LEVELS 8 AND 7
* SCALED SINGLE WORDS, 6..0 PAIRS: THREE MULS A LEVEL); ROUNDED, TIMES 2**(N+1).
* EXAMPLE: EXP(0.0) = 1.0; EXP(1.0) = 2.71828182846 (20000000 52013261), 0.3 UNITS OF BIT
* 39 LOW; ABOUT 4 MS A CALL.
*
* KNOWN INACCURACIES: THE ALGORITHM IS OURS, NOT DIGITEK'S (THE 1965 DECK WAS NOT
* DISASSEMBLED), SO ITS SIZE AND TIME DIFFER FROM THE MEMO'S MAP; IT IS STEP FOR STEP ITS
* TWIN IN FORTRAN/FLOAT39.CPP (SAME WORDS, SAME MULS AND SHIFTS), WHICH
* TESTS/FORTRAN/RUNTIME_TEST.CPP CHECKS BIT FOR BIT. ACCURACY: README.MD.
         IDENT  EXP
         DEF    EXP,EXPF,EXPCORE
XSD      POPD   0100
FSD      POPD   0101
LDP      POPD   0125
EXP      DATA   0
         BRM    ARG1
         BRM    EXPCORE
         BRR    EXP
EXPF     EQU    EXP
* ARG1: ONE REAL ARGUMENT INTO A:B (201SYS, FSD, 202SYS, LDP*); ARGH = ITS HIGH WORD.
ARG1     DATA   0
         BRM*   0201
         FSD    ARG
         BRM*   0202
         LDP*   ARG
         STA    ARGH
         BRR    ARG1
* ------------------------------------------------------------ EXP
EXPCORE  DATA   0
         SKE    K0
         BRU    EX1
         LDP    ONE
         BRR    EXPCORE
EX1      STA    EXH
         STE
         CXA
         SKG    K10
         BRU    EX3
         LDA    EXH
         SKA    K4000000
         BRU    EXZ
EXOV     LDA    K1
         STA    017
         LDA    K3777777
         LDB    K7777737
         BRR    EXPCORE
EXZ      CLA
         CLB
         BRR    EXPCORE
* X = E, A:B = P (EXPONENT FIELD CLEARED). |X| < 1/4: N = 0, R = P*2**E.
EX3      STX    EXE
         STB    EXL
         SKG    KM2
         BRU    EXS
* N FROM X*2**15 (P SHIFTED RIGHT 8-E) TIMES LOG2(E)/2: A:B = X*LOG2(E)*2**38
         LDA    K8
         SUB    EXE
         CAX
         LDA    EXH
         RSH    0,2
         MUL    KL2E
         ADD    K20000
         RSH    14
         STA    EXN
* R = P*2**E MODULO 2**48 (P'S LOW BIT IS 0, SO RSH 1 THEN LSH E+1)
         LDX    EXE
         LDA    EXH
         LDB    EXL
         RSH    1
         LSH    1,2
         BRM    SPLIT
* MINUS N*LN2*2**47 = N*G2*2**24 + 2N*GW + N*G0 (MODULO 2**48)
         LDA    EXN
         MUL    KG2
         RSH    1
         STB    T1
         LDA    EXN
         MUL    KGW
         STA    T2
         CBA
         CLB
         RCY    3
         STA    T3
         LDA    EXN
         MUL    KG0
         RSH    3
         ADD    T3
         STA    T3
         LDA    RL
         SUB    T3
         STA    RL
         LDA    RH
         SUB    T1
         SUB    T2
         STA    RH
         BRU    EXP8
EXS      CLA
         STA    EXN
         CLA
         SUB    EXE
         CAX
         LDA    EXH
         RSH    0,2
         BRM    SPLIT
* LEVEL 8, 7: SINGLE WORDS (Q8*2**16, Q7*2**13); LEVEL 6 A PAIR
EXP8     LDA    RH
         MUL    KQ8
         RSH    3
         ADD    KQ7
         MUL    RH
         RSH    13
         ADD    KQ6H
         STA    QH
         CBA
         CLB
         RCY    3
         ADD    KQ6L
         STA    QL
* LEVELS 5..0: Q = C + R*Q ON PAIRS, QH*RH EXACT, THE CROSS PRODUCTS' HIGH WORDS
         LDX    KM6
EXLP     LDA    QH
         MUL    RL
         STA    T1
         LDA    QL
         MUL    RH
         ADD    T1
         ADD    QLT+6,2
         STA    T1
         LDA    QH
         MUL    RH
         ADD    QHT+6,2
         STA    QH
         CBA
         CLB
         RCY    3
         ADD    T1
         STA    QL
         BRX    EXLP
* A:B = EXP(R)/2 * 2**47 IN [0.35, 0.71); X = N+1, ONE NOD AT MOST
         CLB
         RSH    21
         ADD    QH
         LDX    EXN
         BRX    *+1
         NOD    1
         STA    T1
         CXA
         SKG    K377
         BRU    EXR1
         BRU    EXOV
EXR1     SKG    KM401
         BRU    EXZ
         LDA    T1
         LDE
         ROV
         BRR    EXPCORE
* SPLIT: A:B = R*2**47 INTO RH = A, RL = B/8 (LOGICAL SHIFT: RCY WITH B CLEAR)
SPLIT    DATA   0
         STA    RH
         CBA
         CLB
         RCY    3
         STA    RL
         BRR    SPLIT
* ------------------------------------------------------------ CONSTANTS AND CELLS
* FORTRAN/FLOAT39_CONSTANTS.INC KEXP* (TOOLS/REAL39_COEFFICIENTS.PY)
ONE      DATA   01,020000000
KL2E     DATA   027052436
KG2      DATA   026134414
KGW      DATA   077372164
KG0      DATA   067465362
KQ8      DATA   032057633
KQ7      DATA   032065302
KQ6H     DATA   013302
KQ6L     DATA   073053243
QHT      DATA   0104211,0525253,02525253
         DATA   010000000,020000000,020000001
QLT      DATA   072002252,075261073,075321276
         DATA   077777716,077777515,070000020
ARG      BSS    2
ARGH     DATA   0
EXH      DATA   0
EXL      DATA   0
EXE      DATA   0
EXN      DATA   0
RH       DATA   0
RL       DATA   0
QH       DATA   0
QL       DATA   0
T1       DATA   0
T2       DATA   0
T3       DATA   0
K0       DATA   0
K1       DATA   1
K8       DATA   8
K10      DATA   8
K20000   DATA   020000
K377     DATA   255
K3777777 DATA   037777777
K4000000 DATA   040000000
K7777737 DATA   077777377
KM2      DATA   -2
KM6      DATA   -6
KM401    DATA   -257
         END
