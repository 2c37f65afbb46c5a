* MATHLOG.S -- ALOG, ALOGF, ELOG, ELOGF; LOGCORE FOR 230SYS. X = M*2**E, M IN [.707,1.414),
* Z = (M-1)/(M+1), LN M = 2Z*S(W), W = Z*Z, S THE SERIES 1 + W/3 + W**2/5 + ...
* ECONOMIZED TO DEGREE 5 (FORTRAN/FLOAT39.CPP); + E*LN2HI + E*LN2LO.
* EXAMPLE: ALOG(1.0) = 0; ALOG(X <= 0) SETS THE INDICATOR (017) AND GIVES -5.8E76.
*
* KNOWN INACCURACIES: THE ALGORITHM IS OURS, NOT DIGITEK'S (THE 1965 DECK WAS NOT
* DISASSEMBLED), SO ITS SIZE AND TIME DIFFER FROM THE MEMO'S MAP; IT IS THE SEQUENCE OF
* POPS OF ITS TWIN IN FORTRAN/FLOAT39.CPP (SAME CONSTANT WORDS, SAME ORDER), WHICH
* TESTS/FORTRAN/RUNTIME_TEST.CPP CHECKS BIT FOR BIT. ACCURACY: README.MD.
         IDENT  ALOG
         DEF    ALOG,ALOGF,ELOG,ELOGF,LOGCORE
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
LOGCORE     DATA   0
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
LG2      STE
         STX    LGE
         STD    LGM
         FLS    SQRTH
         SKA    K4000000
         BRU    LG3
         BRU    LG4
LG3      LDA    K1
         STA    MSCN
         LDP    LGM
         BRM    MSCALE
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
         LDX    KM5
LGL      FLM    LGW
         FLA    LOGT+12,2
         BRX    LGL
         FLM    LGZ
         STD    T2
         LDA    K1
         STA    MSCN
         LDP    T2
         BRM    MSCALE
         STD    LGLN
         LTF    LGE
         STD    LGFE
         FLM    LN2LO
         FLA    LGLN
         STD    T2
         LDP    LGFE
         FLM    LN2HI
         FLA    T2
         BRR    LOGCORE
* ------------------------------------------------------------ CONSTANTS AND CELLS
ONE      DATA   01,020000000
LN2HI    DATA   00,026134413
LN2LO    DATA   067465751,037372163
SQRTH    DATA   046376000,026501171
LOGT     DATA   061117775,031062706
         DATA   061725775,034304047
         DATA   022203776,022222416
         DATA   042450776,031463145
         DATA   025316777,025252525
         DATA   01,020000000
ARG      BSS    2
ARGH     DATA   0
T2       BSS    2
LGE      DATA   0
LGM      BSS    2
LGZ      BSS    2
LGW      BSS    2
LGLN     BSS    2
LGFE     BSS    2
K0       DATA   0
K1       DATA   1
K1377    DATA   01377
K4000000 DATA   040000000
KM5      DATA   -5
         END
