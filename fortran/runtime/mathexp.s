* MATHEXP.S -- EXP, EXPF; EXPCORE (A:B IN, A:B OUT) FOR 230SYS. N = NEAREST(X*LOG2 E),
* R = (X - N*LN2HI) - N*LN2LO, A DEGREE-8 POLYNOMIAL (HORNER; THE TAYLOR SERIES
* ECONOMIZED ON -LN2/2..LN2/2, FORTRAN/FLOAT39.CPP), TIMES 2**N.
* EXAMPLE: EXP(0.0) = 1.0; EXP(1.0) = 2.71828182846 TO 1.6 UNITS OF BIT 39.
*
* KNOWN INACCURACIES: THE ALGORITHM IS OURS, NOT DIGITEK'S (THE 1965 DECK WAS NOT
* DISASSEMBLED), SO ITS SIZE AND TIME DIFFER FROM THE MEMO'S MAP; IT IS THE SEQUENCE OF
* POPS OF ITS TWIN IN FORTRAN/FLOAT39.CPP (SAME CONSTANT WORDS, SAME ORDER), WHICH
* TESTS/FORTRAN/RUNTIME_TEST.CPP CHECKS BIT FOR BIT. ACCURACY: README.MD.
         IDENT  EXP
         DEF    EXP,EXPF,EXPCORE
         REF    MSCALE,MNEAR,MSCN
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
EXPCORE     DATA   0
         SKE    K0
         BRU    EX1
         LDP    ONE
         BRR    EXPCORE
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
         BRR    EXPCORE
EXZ      CLA
         CLB
         BRR    EXPCORE
EX3      LDP    EXX
         FLM    LOG2E
         BRM    MNEAR
         STA    EXN
         STA    MSCN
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
         LDX    KM8
EXL      FLM    EXR
         FLA    EXPT+18,2
         BRX    EXL
         BRM    MSCALE
         BRR    EXPCORE
* ------------------------------------------------------------ CONSTANTS AND CELLS
ONE      DATA   01,020000000
LOG2E    DATA   045127001,027052435
LN2HI    DATA   00,026134413
LN2LO    DATA   067465751,037372163
EXPT     DATA   056660761,032057574
         DATA   043121764,032065240
         DATA   073273767,026602612
         DATA   012554772,021042040
         DATA   030427774,025252525
         DATA   032116776,025252525
         DATA   077774777,037777777
         DATA   077772000,037777777
         DATA   01,020000000
ARG      BSS    2
ARGH     DATA   0
T2       BSS    2
T4       BSS    2
EXX      BSS    2
EXN      DATA   0
EXFN     BSS    2
EXR      BSS    2
K0       DATA   0
K1       DATA   1
K10      DATA   8
K3777777 DATA   037777777
K4000000 DATA   040000000
K7777737 DATA   077777377
KM8      DATA   -8
         END
