* MATHSIN.S -- SIN, SINF, COS, COSF. N = NEAREST(X*2/PI), R = X - N*PI/2 IN THREE PARTS,
* QUADRANT (N + 0 FOR SIN, N + 1 FOR COS), TAYLOR TO R**15 (SIN) OR R**16 (COS).
* EXAMPLE: COS(0.0) = 1.0 EXACTLY; ABS(X) >= 2**22 SETS THE INDICATOR AND GIVES 0.
*
* KNOWN INACCURACIES: THE ALGORITHM IS OURS, NOT DIGITEK'S (THE 1965 DECK WAS NOT
* DISASSEMBLED), SO ITS SIZE AND TIME DIFFER FROM THE MEMO'S MAP; IT IS THE SEQUENCE OF
* POPS OF ITS TWIN IN FORTRAN/FLOAT39.CPP (SAME CONSTANT WORDS, SAME ORDER), WHICH
* TESTS/FORTRAN/RUNTIME_TEST.CPP CHECKS BIT FOR BIT. ACCURACY: README.MD.
         IDENT  SIN
         DEF    SIN,SINF,COS,COSF
         REF    MNEAR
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
* ARG1: ONE REAL ARGUMENT INTO A:B (201SYS, FSD, 202SYS, LDP*); ARGH = ITS HIGH WORD.
ARG1     DATA   0
         BRM*   0201
         FSD    ARG
         BRM*   0202
         LDP*   ARG
         STA    ARGH
         BRR    ARG1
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
         BRM    MNEAR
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
* ------------------------------------------------------------ CONSTANTS AND CELLS
TWOPI    DATA   055623000,024276301
HP1      DATA   01,031103755
HP2      DATA   0751,024210264
HP3      DATA   030630721,030215142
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
ARG      BSS    2
ARGH     DATA   0
T2       BSS    2
T4       BSS    2
SCQ      DATA   0
SCQQ     DATA   0
SCNN     DATA   0
SCX      BSS    2
SCFN     BSS    2
SCR      BSS    2
SCW      BSS    2
K0       DATA   0
K1       DATA   1
K2       DATA   2
K26      DATA   22
K3       DATA   3
KM10     DATA   -8
KM7      DATA   -7
         END
