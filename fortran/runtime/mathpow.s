* MATHPOW.S -- ** (230SYS): FFA/XFA X; FNA/XNA Y; BRM* 0230. A REAL Y: EXP(Y*ALOG(X)) AS THE
* ORIGINAL DOES; AN INTEGER Y, OR A REAL ONE OF INTEGRAL VALUE: MULTIPLICATION (THE 1965 LIBRARY'S X**2 TAKES 1.9 MS, TWO
* FLMS' WORTH: TIMING-PROBE), SO A NEGATIVE X IS FINE; BOTH INTEGER: THE NEAREST INTEGER
* OF THAT (2**3 = 8, (-2)**3 = -8).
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
         LDA*   PWA
         BRU    PWINT
PW4      LDP*   PWA
         STD    PWY
* A REAL Y OF INTEGRAL VALUE, |Y| < 2**23, IS AN INTEGER EXPONENT, AS IN THE 1965 LIBRARY
* (ITS X**2.0 TAKES TWO FLMS' TIME, TIMING-PROBE); Y = 0 IS N = 0
         SKE    K0
         BRU    PWR1
         BRU    PWINT
PWR1     STE
         CXA
         SKG    K0
         BRU    PW7A
         SKG    K23
         BRU    PWR2
         BRU    PW7A
* INTEGRAL WHEN THE FRACTION BITS BELOW THE INTEGER PART ARE 0: A:B (STE CLEARED THE
* EXPONENT FIELD) SHIFTED LEFT E+1 IS THEN 0 (OV FROM THE SHIFT IS RESET)
PWR2     LDA    PWY+1
         LSH    1,2
         ROV
         SKE    K0
         BRU    PW7A
         CBA
         SKE    K0
         BRU    PW7A
         LDP    PWY
         XST    PWN
         LDA    PWN
         BRU    PWINT
PW7A     LDA    PWX+1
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
         BRU    PW8
* ------------------------------------------------------------ AN INTEGER EXPONENT N
* BY REPEATED SQUARING: R = 1.0; WHILE M = |N| > 0: IF M ODD, R = R*X; M = M/2 (AS
* UNSIGNED); X = X*X IF M > 0. N < 0: 1.0/R. SO (-2.0)**3 = -8.0, AS FORTRAN II MEANS IT.
PWINT    STA    PWN
         LDA    PWX+1
         SKE    K0
         BRU    PWI0
* X = 0: 0**N = 0 FOR N > 0, ELSE THE OVERFLOW RESULT (AS FOR 0.0**Y)
         LDA    PWN
         SKG    K0
         BRU    PWOV
         CLA
         CLB
         BRU    PW8
PWI0     LDA    PWN
         SKA    K4000000
         CNA
         STA    PWM
         LDP    ONE
         STD    PWR
PWI1     LDA    PWM
         SKA    K1
         BRU    PWI2
         BRU    PWI3
PWI2     LDP    PWR
         FLM    PWX
         STD    PWR
PWI3     LDA    PWM
         RSH    1
         ETR    K3777777
         STA    PWM
         SKE    K0
         BRU    PWI4
         BRU    PWI5
PWI4     LDP    PWX
         FLM    PWX
         STD    PWX
         BRU    PWI1
PWI5     LDA    PWN
         SKA    K4000000
         BRU    PWI6
         LDP    PWR
         BRU    PW8
PWI6     LDP    ONE
         FLD    PWR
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
PWN      DATA   0
PWM      DATA   0
PWR      BSS    2
ONE      DATA   01,020000000
K0       DATA   0
K1       DATA   1
K23      DATA   23
K1000000 DATA   01000000
K37777   DATA   037777
K3777777 DATA   037777777
K4000000 DATA   040000000
K7777737 DATA   077777377
* ------------------------------------------------------------ 230SYS SLOT
         AORG   0230
         BRU    POWER
         END
