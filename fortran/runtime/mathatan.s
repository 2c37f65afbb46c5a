* MATHATAN.S -- ATAN, ATANF (ATAN(Y)) AND ATQA (ATAN(Y/X), TWO ARGUMENTS) IN FIXED POINT,
* AS THE 1965-66 LIBRARY'S ATAN DECK COMPUTES THEM: SAME BITS, SAME REGISTERS, SAME 920
* TIME (TESTS/FORTRAN/ORIGINAL_TEST.CPP); TWIN: FORTRAN/FLOAT39.CPP ATAN_YX().
*
* EXAMPLE: ATAN(1.0) = 0.785398163397 (A=31103755 B=24210000).
*
* CALLED AS FFA Y; [FNA X;] BRM ATAN. THE TABLE AT 071 HOLDS THE ARGUMENTS (ONE WHEN 015
* IS ONE PAST THE BASE: X = 1.0, ATONE).
*  Z = MIN(|Y|,|X|) / MAX (FLD), FLAGGED IN ATFLG WHEN |Y| IS THE LARGER (THE RESULT IS
*  THEN PI/2 LESS); Z AS A FIXED-POINT FRACTION (ATFIX);
*  BELOW 1/32 ATAN Z IS THE SERIES (ATSER) ALONE; OTHERWISE THE SIXTEENTH C = (K+1)/16
*  JUST BELOW Z (COUNTED BY SUBTRACTING; X = 040000 + 2K INDEXES THE TABLES, WHOSE ODD
*  WORDS ARE OTHER CONSTANTS AND CELLS) GIVES ATAN Z = ATAN C + ATAN((Z-C)/(1+ZC)), ATAN C
*  FROM ATAT AND THE SERIES OF THE QUOTIENT;
*  PI LESS THE RESULT FOR A NEGATIVE X; THE SIGN OF Y*X.
*  Y = 0 GIVES 0 (X >= 0) OR PI; X = 0 GIVES PI/2.
* X IS KEPT.
*
* KNOWN INACCURACIES: NONE AGAINST THE 1965-66 DECK.
         IDENT  ATAN
         DEF    ATAN,ATANF,ATQA
DPM      POPD   0155
FLD      POPD   0145
FLN      POPD   0147
ATAN     DATA   0
         STX    ATSX
         LDX*   071
         LDA    1,2
         LDB    0,2
         STA    ATFLG
         SKA    KSIGN
         FLN    0
         STA    ATSGN
         STA    ATYH
         STB    ATYL
* ONE ARGUMENT OR TWO: X = THE ADDRESS OF THE SECOND (1.0 WHEN NONE)
         LDA    015
         SUB    K1
         SKE    071
         BRU    AT2ARG
         EAX    ATONE
         BRU    AT1
AT2ARG   CAX
         LDX    0,2
AT1      LDA    ATSGN
         SKE    K0
         BRU    ATX
* Y = 0: 0 FOR X >= 0, PI FOR A NEGATIVE X
         SKN    1,2
         BRU    ATOUT
         LDA    ATPI4+1
         LDB    ATPI4
         BRU    ATNRM
ATX      LDA    1,2
         LDB    0,2
         STA    ATXS
         EOR    ATFLG
         STA    ATSGN
         LDA    1,2
         SKA    KSIGN
         FLN    0
         SKE    K0
         BRU    ATDIV
* X = 0: PI/2
         LDA    ATPI4+1
         LDB    ATPI4
         FLN    0
         EAX    1
         BRU    ATLDE
* THE SMALLER OVER THE LARGER; |X| < |Y| BY THE EXPONENTS, OR EQUAL EXPONENTS AND HIGH WORDS
ATDIV    SKD    ATYL
         BRU    ATEQ
ATSWAP   LDX    KONES
ATQUOT   STX    ATFLG
         FLD    ATYL
         STE
         STA    ATZH
         STB    ATZL
         STX    ATE
         XXA
         SKG    K0
         BRU    ATZ1
         XXA
         BRU    ATZ2
ATZ1     XXA
         BRM    ATFIX
ATZ2     STA    ATDH
         STB    ATDL
* K: X = 040000, + 2 FOR EACH 1/16 ABOVE 1/32
         LDX    ATC+5
         SUB    ATC+3
         SKA    KSIGN
         BRU    ATSMAL
ATCNT    SUB    ATC
         SKA    KSIGN
         BRU    ATK
         BRX    *+1
         BRX    ATCNT
ATK      LDA    ATDH
         STX    ATKX
         STB    ATZL
* 1 + Z C (/4, FLOATING) AS THE DIVISOR, Z - C AS THE DIVIDEND
         MUL    ATC,2
         XMA    ATZL
         STB    ATZH
         RCY    1
         MUL    ATC,2
         LCY    1
         ADD    ATZH
         ABC
         ADC    ATZL
         ADD    ATC+6
         EAX    2
         NOD    1
         LDE
         XMA    ATDH
         XAB
         XMA    ATDL
         LDX    ATKX
         XAB
         SUB    ATC,2
         LDX    K1
         NOD    40
         LDE
         FLD    ATDL
         STE
         XXA
         BRM    ATSER
         BRM    ATFIX
         LDX    ATKX
         XAB
         ADD    ATAT,2
         XAB
         ADC    ATAT+1,2
         SKN    ATFLG
         BRU    ATHALF
* PI/2 LESS (FOR |Y| > |X|)
ATCOMP   XAB
         ADD    ATPI4
         CNA
         XAB
         ADC    ATPI4+1
         EOR    KONES
ATHALF   RSH    1
         SKN    ATXS
         BRU    ATNRM
* PI LESS, FOR A NEGATIVE X
ATPIL    XAB
         ADD    ATPI4
         XAB
         ADC    ATPI4+1
ATNRM    EAX    2
         NOD    12
ATLDE    LDE
ATOUT    LDX    ATSX
         SKN    ATSGN
         BRR    ATAN
         FLN    0
         BRR    ATAN
* Z BELOW 1/32: THE SERIES ALONE
ATSMAL   LDA    ATE
         LDB    ATZL
         LDX    ATZH
         BRM    ATSER
         SKN    ATFLG
         BRU    ATSM1
         BRM    ATFIX
         BRU    ATCOMP
ATSM1    SKN    ATXS
         BRU    ATLDE
         BRM    ATFIX
         RSH    1
         BRU    ATPIL
* ATSER: A = THE EXPONENT E OF W, X = ITS HIGH WORD, B ITS LOW FRACTION. E <= -20: W AS IT
* IS; OTHERWISE V = W/2, WW = V**2, V(C0 + WW(C1 + WW(C2 + WW C3))) BY DPM, EACH LEVEL
* SHIFTED BY -2(E+1); NOD 3.
ATSER    DATA   0
         SKG    ATC+7
         BRU    ATSER1
         XXA
         RSH    1
         BRX    *+1
         STX    ATE
         STA    ATZH
         STB    ATZL
         CXA
         ADD    ATE
         CNA
         CAX
         LDA    ATZH
         DPM    ATZL
         STA    ATDH
         STB    ATDL
         DPM    ATS+6
         RSH    0,2
         XAB
         ADD    ATS+4
         XAB
         ADC    ATS+5
         DPM    ATDL
         RSH    0,2
         XAB
         ADD    ATS+2
         XAB
         ADC    ATS+3
         DPM    ATDL
         RSH    0,2
         XAB
         ADD    ATS
         XAB
         ADC    ATS+1
         DPM    ATZL
         LDX    ATE
         NOD    3
         BRR    ATSER
ATSER1   XXA
         BRR    ATSER
* ATFIX: A:B = THE VALUE, X = ITS EXPONENT E: SHIFTED RIGHT 1 - E PLACES (-E > 62: 0)
ATFIX    DATA   0
         XXA
         CNA
         SKG    K62
         BRU    ATFIX1
         RCH    03,2
ATFIX1   XXA
         RSH    1,2
         BRR    ATFIX
* EQUAL EXPONENTS: THE HIGH WORDS DECIDE; |X|'S EXPONENT GREATER: Y/X
ATEQ     XXA
         SKA    ATC+1
         BRU    ATGT
         XXA
         SKG    ATYH
         BRU    ATSWAP
ATNOSW   XMA    ATYH
         XAB
         XMA    ATYL
         RCH    014,2
         BRU    ATQUOT
ATGT     XXA
         BRU    ATNOSW
ATANF    EQU    ATAN
ATQA     EQU    ATAN
* THE SIXTEENTHS C = (K+1)/16 AT ATC+2K; THE ODD WORDS BETWEEN HOLD OTHER CONSTANTS
* (0377, 1/32, 040000, -20) AND CELLS, AND ATONE (1.0) FOLLOWS C7 = 1/2
ATC      DATA   02000000,0377,04000000,01000000,06000000,040000,010000000,-20
         DATA   012000000
ATE      DATA   0
         DATA   014000000
ATKX     DATA   0
         DATA   016000000
ATSGN    DATA   0
         DATA   020000000
ATONE    DATA   1,020000000
* ATAN C, C = 1/16 .. 1/2 (LOW, HIGH; FIXED POINT)
ATAT     DATA   051525434,01772556,077113111,03726672,020362374,05573031,01260710,07326147
         DATA   025737032,010740027,021446450,012227437,042570244,013400517,052104070,014441766
* THE SERIES' COEFFICIENTS (LOW, HIGH), LOWEST ORDER FIRST; -PI/4 (FIXED POINT); THE
* CELLS IN THE DECK'S ORDER (A Z WITH NOTHING LEFT TO REDUCE INDEXES PAST ATAT INTO THEM)
ATS      DATA   077777560,037777777,025252606,065252525,046314631,06314631,033333360,073333333
ATPI4    DATA   053567505,046674022
K62      DATA   62
ATZL     DATA   0
ATZH     DATA   0
ATDL     DATA   0
ATDH     DATA   0
ATYL     DATA   0
ATYH     DATA   0
ATSX     DATA   0
ATXS     DATA   0
ATFLG    DATA   0
K0       DATA   0
K1       DATA   1
KSIGN    DATA   040000000
KONES    DATA   077777777
         END
