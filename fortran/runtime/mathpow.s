* MATHPOW.S -- ** (230SYS): FFA/XFA X; FNA/XNA Y; BRM* 0230. EXP(Y*ALOG(X)) AS THE ORIGINAL DOES;
* BOTH INTEGER: THE NEAREST INTEGER OF THE REAL RESULT (2**3 = 8).
*
* KNOWN INACCURACIES: THE ALGORITHM IS OURS, NOT DIGITEK'S (THE 1965 DECK WAS NOT
* DISASSEMBLED), SO ITS SIZE AND TIME DIFFER FROM THE MEMO'S MAP; IT IS THE SEQUENCE OF
* POPS OF ITS TWIN IN FORTRAN/FLOAT39.CPP (SAME CONSTANT WORDS, SAME ORDER), WHICH
* TESTS/FORTRAN/RUNTIME_TEST.CPP CHECKS BIT FOR BIT. ACCURACY: README.MD.
         IDENT  POWER
         DEF    POWER
         REF    MNEAR,EXPCORE,LOGCORE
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
         BRM    LOGCORE
         FLM    PWY
         BRM    EXPCORE
PW8      STD    T2
         LDA    PW0
         MRG    PW1
         SKA    K1000000
         BRU    PW9
         LDP    T2
         BRM    MNEAR
         BRR    POWER
PW9      LDP    T2
         BRR    POWER
* ------------------------------------------------------------ CONSTANTS AND CELLS
T2       BSS    2
PWP      DATA   0
PW0      DATA   0
PW1      DATA   0
PWA      DATA   0
PWX      BSS    2
PWY      BSS    2
K0       DATA   0
K1       DATA   1
K1000000 DATA   01000000
K37777   DATA   037777
K3777777 DATA   037777777
K4000000 DATA   040000000
K7777737 DATA   077777377
* ------------------------------------------------------------ 230SYS SLOT
         AORG   0230
         BRU    POWER
         END
