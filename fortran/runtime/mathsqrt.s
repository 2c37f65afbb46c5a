* MATHSQRT.S -- SQRT, SQRTF: SQUARE ROOT. X = M*2**2K, M IN [.25,1); Y = 17/48 + 2/3*M, THREE NEWTON
* STEPS Y = (Y + M/Y)/2, THEN Y + ONE UNIT OF BIT 39 IF ITS SQUARE IS STILL <= M.
* EXAMPLE: SQRT(4.0) = 2.0 EXACTLY (A=20000000 B=00000002).
*
* KNOWN INACCURACIES: THE ALGORITHM IS OURS, NOT DIGITEK'S (THE 1965 DECK WAS NOT
* DISASSEMBLED), SO ITS SIZE AND TIME DIFFER FROM THE MEMO'S MAP; IT IS THE SEQUENCE OF
* POPS OF ITS TWIN IN FORTRAN/FLOAT39.CPP (SAME CONSTANT WORDS, SAME ORDER), WHICH
* TESTS/FORTRAN/RUNTIME_TEST.CPP CHECKS BIT FOR BIT. ACCURACY: README.MD.
         IDENT  SQRT
         DEF    SQRT,SQRTF
         REF    MSCALE,MSCN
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
SQRT     DATA   0
         BRM    ARG1
         BRM    SQRT0
         BRR    SQRT
SQRTF    EQU    SQRT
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
         STA    MSCN
         LDP    SQM
         BRM    MSCALE
         STD    SQM
SQ4      LDP    SQB
         FLM    SQM
         FLA    SQA
         STD    SQY
         LDA    KM1
         STA    MSCN
         LDX    KM3
SQL      LDP    SQM
         FLD    SQY
         FLA    SQY
         BRM    MSCALE
         STD    SQY
         BRX    SQL
* THE LAST BIT: UP = Y + 2**(EY-38); Y = UP UNLESS M < UP*UP
         LDB    SQY
         STE
         CXA
         SUB    K45
         STA    MSCN
         LDP    HALF
         BRM    MSCALE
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
         STA    MSCN
         LDP    SQY
         BRM    MSCALE
         BRR    SQRT0
* ------------------------------------------------------------ CONSTANTS AND CELLS
HALF     DATA   00,020000000
SQA      DATA   052525777,026525252
SQB      DATA   025252000,025252525
ARG      BSS    2
ARGH     DATA   0
T1       DATA   0
T2       BSS    2
SQE      DATA   0
SQM      BSS    2
SQY      BSS    2
SQU      BSS    2
K0       DATA   0
K1       DATA   1
K4000000 DATA   040000000
K45      DATA   37
KM1      DATA   -1
KM3      DATA   -3
         END
