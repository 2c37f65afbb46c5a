* MATHATAN.S -- ATAN, ATANF. ABOVE 1: PI/2 - ATAN(1/X); ABOVE TAN 15 DEG: PI/6 + ATAN((X*SQRT3-1)/
* (X+SQRT3)); SERIES X(1 - W/3 + ... + W**10/21).  EXAMPLE: ATAN(1.0) = .785398163397.
*
* KNOWN INACCURACIES: THE ALGORITHM IS OURS, NOT DIGITEK'S (THE 1965 DECK WAS NOT
* DISASSEMBLED), SO ITS SIZE AND TIME DIFFER FROM THE MEMO'S MAP; IT IS THE SEQUENCE OF
* POPS OF ITS TWIN IN FORTRAN/FLOAT39.CPP (SAME CONSTANT WORDS, SAME ORDER), WHICH
* TESTS/FORTRAN/RUNTIME_TEST.CPP CHECKS BIT FOR BIT. ACCURACY: README.MD.
         IDENT  ATAN
         DEF    ATAN,ATANF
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
ATAN     DATA   0
         BRM    ARG1
         BRM    AT0
         BRR    ATAN
ATANF    EQU    ATAN
* ARG1: ONE REAL ARGUMENT INTO A:B (201SYS, FSD, 202SYS, LDP*); ARGH = ITS HIGH WORD.
ARG1     DATA   0
         BRM*   0201
         FSD    ARG
         BRM*   0202
         LDP*   ARG
         STA    ARGH
         BRR    ARG1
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
* ------------------------------------------------------------ CONSTANTS AND CELLS
ONE      DATA   01,020000000
TAN15    DATA   036475777,021114121
SQRT3    DATA   050260001,033554753
PI6      DATA   070132000,020602510
PI2      DATA   024210001,031103755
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
ARG      BSS    2
ARGH     DATA   0
T2       BSS    2
ATS      DATA   0
ATI      DATA   0
ATH      DATA   0
ATA      BSS    2
ATW      BSS    2
K0       DATA   0
K1       DATA   1
K4000000 DATA   040000000
KM12     DATA   -10
         END
