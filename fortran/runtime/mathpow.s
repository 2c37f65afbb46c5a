* MATHPOW.S -- ** (230SYS): FFA X; FNA Y; BRM* 0230 (BOTH REAL), OR XFA I; XNA J; BRM* 0230
* (BOTH INTEGER), AS THE 1965-66 LIBRARY'S 230SYS DECK DOES IT: SAME BITS, SAME REGISTERS,
* SAME 920 TIME (TESTS/FORTRAN/ORIGINAL_TEST.CPP); TWIN: FORTRAN/FLOAT39.CPP POW(), IPOW().
* THE COMPILER FLOATS AN INTEGER EXPONENT OF A REAL BASE (X**I, X**2: Y REAL).
*
* EXAMPLE: 2.0**0.5 = 1.41421356237; 3**4 = 81; (-2.0)**3.0 = -8.0.
*
* REAL:   Y = 2.0 EXACTLY: X*X (FLM).
*         X > 0: EXP(Y * ALOG(X)) (FFA AND BRM, AS COMPILED CODE CALLS THEM).
*         X < 0: Y INTEGRAL (FLOAT(FIX(Y)) = Y): (-X)**Y, NEGATED WHEN FIX(Y) IS ODD --
*           THE SIGN IS CARRIED IN X ACROSS THE CALLS (X = 040000, OR THE TABLE WORD OF X
*           WHOSE BIT 9 IS 0: BRX AFTER EXP BRANCHES TO THE FLN ONLY FOR THE FIRST), SO
*           ALOG AND EXP MUST KEEP X; ANOTHER Y: ERR N**F AND (-X)**Y.
*         X = 0: 0 WHEN Y'S HIGH WORD HAS BIT 1 (Y > 0, OR A FRACTION OF -0.5); Y = 0
*           (-0. TOO): ERR 0**N AND 1.0; ANOTHER NEGATIVE Y: ERR 0**N AND THE LARGEST
*           VALUE (+ 1.0).
* INTEGER: J > 0: I MULTIPLIED IN J-1 TIMES BY XMP (LOW 24 BITS); J = 0: 1 (0**0: ERR
*         0**N); J < 0: (-1)**J FOR I = -1, 1 FOR I = 1, ERR 0**N AND 8388607 FOR I = 0,
*         OTHERWISE 0.
* THE ERRORS TYPE THROUGH BRM 0401, WHICH GOES ON. X IS KEPT.
*
* KNOWN INACCURACIES: NONE AGAINST THE 1965-66 DECK. ACCURACY: -97 TO +61 UNITS OF BIT
* 39 FOR X IN 0.06..1024, Y IN -4..4 (RT63-ARITHMETIC.MD): ALOG'S LAST BITS, TIMES Y LN X.
         IDENT  POWER
         DEF    POWER
         REF    ALOG,EXP
STD      POPD   0107
FFA      POPD   0115
LDP      POPD   0125
FLA      POPD   0131
FLS      POPD   0135
XMP      POPD   0140
FLM      POPD   0141
FLN      POPD   0147
POWER    DATA   0
         STX    PWSX
         LDX    071
         LDA*   1,2
         LDB*   071
         SKB    0254
         BRU    PWREAL
* ------------------------------------------------------------ INTEGER ** INTEGER
         LDB*   074
         SKG    K0
         BRU    PWINEG
         CNA
* X = -J, A = I: BRX COUNTS UP, XMP BY I WHILE BIT 9 OF X IS SET
         RCH    0410
         BRU    PWICNT
PWIMUL   XMP*   074
PWICNT   BRX    PWIMUL
PWOUT    LDX    PWSX
         BRR    POWER
PWINEG   SKA    KONES
         BRU    PWIJN
         LDA    K1
         SKB    KONES
         BRU    PWOUT
         BRU    PWERR0
* J < 0: A = I, X = J, B = 0
PWIJN    RCH    0412
         SKE    KONES
         BRU    PWIJ1
         BRU    PWICNT
PWIJ1    SKE    K1
         BRU    PWIJ2
         BRU    PWOUT
PWIJ2    XAB
         SKB    KONES
         BRU    PWOUT
         LDA    KMAXI
         BRU    PWERR0
* ------------------------------------------------------------ REAL ** REAL
* B = Y'S HIGH WORD, A = ITS LOW WORD; X = THE TABLE WORD OF X (ITS ADDRESS)
PWREAL   LDX    1,2
         LDB    1,2
         LDX*   071
         SKB    KNOT2
         BRU    PWGEN
         SKE    K2
         BRU    PWGEN
* Y = 2.0
         LDA    1,2
         LDB    0,2
         FLM*   074
         BRU    PWOUT
PWGEN    STB    PWY+1
         STA    PWY
         LDA    1,2
         SKG    K0
         BRU    PWXLE0
         LDB    0,2
PWLOG    STD    PWT
         FFA    PWT
         BRM    ALOG
         FLM    PWY
         STD    PWT
         FFA    PWT
         BRM    EXP
         BRX    PWNEG
         BRU    PWOUT
PWNEG    FLN    0
         BRU    PWOUT
* X = 0 (A = 0, B = Y'S HIGH WORD)
PWXLE0   SKE    K0
         BRU    PWXNEG
         SKB    KHALF
         BRU    PWZERO
         SKB    KONES
         LDP    PWMAX
         FLA    PWONE
PWERR0   BRM    0401
         DATA   '0**N'
         BRU    PWOUT
PWZERO   CAB
         BRU    PWOUT
* X < 0: Y INTEGRAL?
PWXNEG   LDP    PWY
         BRM*   0266
         STA    PWN
         BRM*   0267
         FLS    PWY
         SKA    KONES
         BRU    PWNOTI
         LDA    1,2
         LDB    PWN
         SKB    K1
         LDX    KODD
         LDB*   074
PWABS    FLN    0
         BRU    PWLOG
PWNOTI   LDP*   074
         BRM    0401
         DATA   'N**F'
         BRU    PWABS
KODD     DATA   040000
K2       DATA   2
KNOT2    DATA   057777777
PWONE    DATA   1,020000000
PWMAX    DATA   077777377
KMAXI    DATA   037777777
PWSX     DATA   0
PWN      DATA   0
PWT      DATA   0,0
PWY      DATA   0,0
K0       DATA   0
K1       DATA   1
KHALF    DATA   020000000
KONES    DATA   077777777
* ------------------------------------------------------------ THE 230SYS SLOT
         AORG   0230
         BRU    POWER
         END
