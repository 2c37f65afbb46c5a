* MATH.S -- HELPERS OF THE LIBRARY FUNCTIONS (MATH*.S): MNEAR, MSCALE; 231SYS, 232SYS.
*   MNEAR:  A = FIX(A:B +- 0.5), THE NEAREST INTEGER (HALVES AWAY FROM ZERO).
*   MSCALE: A:B = A:B * 2**MSCN BY EXPONENT ARITHMETIC (FLOAT39 SCALE), X KEPT.
*   231SYS: BRM* 0231 FIXES A:B INTO A (XST, TRUNCATED); 232SYS: BRM* 0232 FLOATS THE
*           INTEGER IN A INTO A:B (LTF). THE ORIGINAL COMPILER'S CODE CALLS THEM FOR A
*           STATEMENT FUNCTION'S VALUE OF THE OTHER TYPE AND FOR AN INTEGER EXPRESSION
*           THAT A REAL ** TAKES (ROLES INFERRED FROM THOSE CALLS: NO LISTING OF THE
*           1965 RUN-TIME SHOWS THEM).
* EXAMPLE: A:B = 2.5, BRM MNEAR GIVES A = 3; MSCN = -1, BRM MSCALE GIVES 1.25.
* KNOWN INACCURACIES: NONE KNOWN; BOTH ARE ONE STEP OF THE TWIN (FORTRAN/FLOAT39.CPP).
         IDENT  MATH
         DEF    MNEAR,MSCALE,MSCN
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
* ------------------------------------------------------------ HELPERS
* MNEAR: A = FIX(A:B +- 0.5), THE NEAREST INTEGER (HALVES AWAY FROM ZERO).
MNEAR     DATA   0
         SKA    K4000000
         BRU    NR1
         FLA    HALF
         BRU    NR2
NR1      FLS    HALF
NR2      XST    NRN
         LDA    NRN
         BRR    MNEAR
* MSCALE: A:B = A:B * 2**MSCN BY EXPONENT ARITHMETIC (FLOAT39 MSCALE); X KEPT.
MSCALE    DATA   0
         SKE    K0
         BRU    SL1
         BRR    MSCALE
SL1      STX    SLX
         STA    SLA
         STE
         CXA
         ADD    MSCN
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
         BRR    MSCALE
SLOVN    LDA    K4000000
         LDB    K1377
         BRR    MSCALE
SL2      SKG    KM401
         BRU    SLZ
         LDX    SLE
         LDA    SLA
         LDE
         LDX    SLX
         BRR    MSCALE
SLZ      LDX    SLX
         CLA
         CLB
         BRR    MSCALE
* ------------------------------------------------------------ CONSTANTS AND CELLS
HALF     DATA   00,020000000
MSCN      DATA   0
SLX      DATA   0
SLA      DATA   0
SLE      DATA   0
NRN      DATA   0
K0       DATA   0
K1       DATA   1
K1377    DATA   01377
K377     DATA   255
K3777777 DATA   037777777
K4000000 DATA   040000000
K7777737 DATA   077777377
KM401    DATA   -257
* ------------------------------------------------------------ 231SYS, 232SYS
FIXA     DATA   0
         XST    FLTW
         LDA    FLTW
         BRR    FIXA
FLOATA   DATA   0
         STA    FLTW
         LTF    FLTW
         BRR    FLOATA
FLTW     DATA   0
         AORG   0231
         BRU    FIXA
         BRU    FLOATA
         END
