* FP.S -- THE FLOATING-POINT AND INTEGER POPS OF THE FORTRAN II RUN-TIME.
*
* EXAMPLE: A:B = 1.5 (A=30000000 B=00000001), Y = 2.5 AT 3000 (00000002 24000000):
*     FLM 3000  GIVES A=36000000 B=00000003 (3.75); FLD 3000 ON 1.0 GIVES 0.4.
*
* THE ALGORITHMS ARE THOSE OF FORTRAN/FLOAT39.H (NORMALISE, FLA, FLM, FLD, FLOAT, FIX),
* WRITTEN ONCE THERE; FLOAT39.CPP IS THE BIT-EXACT C++ TWIN AND TESTS/FORTRAN/
* RUNTIME_TEST.CPP COMPARES THE TWO ON 100,000 RANDOM OPERAND PAIRS PER POP.
* REAL = 2 WORDS, LOW WORD (15 FRACTION BITS + EXPONENT IN BITS 15-23) AT THE LOWER
* ADDRESS, A:B = HIGH:LOW (FORTRAN2.MD 4.2). POP NUMBERS FROM FORTRAN/RUNTIME_ABI.H
* (FORTRAN2.MD 4.3), ALSO DPS/DPA/DPM (DOUBLE-LENGTH FIXED POINT). ENTRY: LOCATION 0 HOLDS THE MARK, EAX* 0 GIVES THE OPERAND
* ADDRESS; THE REAL-OPERAND POPS DOUBLE X FIRST (2-WORD ELEMENTS). EVERY HANDLER
* RETURNS THROUGH EXIT: X RESTORED, OV RESET, BRR 0. THE CODE IS RELOCATABLE; THE
* POP VECTOR WORDS AND THE OVERFLOW INDICATOR (017) ARE ABSOLUTE (FORTRAN2.MD 5.5).
*
* KNOWN INACCURACIES: RT63'S OWN INSTRUCTION SEQUENCES WERE NOT AVAILABLE; THESE FOLLOW
* ITS DESCRIPTION (TRUNCATION, NO AL*ML TERM, Q+(R-Q*ML)/MH), SO TIMES AND LAST BITS MAY
* DIFFER FROM THE 1965 CODE. XDV BY ZERO SETS THE INDICATOR AND GIVES 0. THE OVERFLOW
* INDICATOR (017) IS SET TO 1. THE DOUBLE-LENGTH SUMS NEED ADD'S CARRY IN BIT 0 OF X
* (CPUCONFIG::CARRY_INTO_X0, ON FOR BOTH MODELS; THE DIGITEK RUN-TIME NEEDS IT TOO).
*
         IDENT  FP
* ------------------------------------------------------------ HANDLERS
LDPH     STX    SAVX
         CXA
         ADD    SAVX
         CAX
         EAX*   0
         LDA    1,2
         LDB    0,2
         BRU    EXIT
STDH     STA    XH
         STX    SAVX
         CXA
         ADD    SAVX
         CAX
         EAX*   0
         LDA    XH
         STA    1,2
         STB    0,2
         BRU    EXIT
FLNH     STX    SAVX
         BRM    NEGAB
         BRU    EXIT
LTFH     STX    SAVX
         EAX*   0
         LDA    0,2
         BRM    FLOATA
         BRU    EXIT
LTXH     BRM    REALEA
         LDA    1,2
         LDB    0,2
         BRM    FIXAB
         BRU    EXIT
XSTH     STX    SAVX
         BRM    FIXAB
         STA    XR
         LDX    SAVX
         EAX*   0
         LDA    XR
         STA    0,2
         BRU    EXIT
FSTH     STX    SAVX
         BRM    FLOATA
         STA    XH
         LDX    SAVX
         BRM    REALEA
         LDA    XH
         STA    1,2
         STB    0,2
         BRU    EXIT
XMPH     STX    SAVX
         EAX*   0
         MUL    0,2
         RSH    1
         CBA
         BRU    EXIT
XDVH     STX    SAVX
         EAX*   0
         STA    T1
         LDA    0,2
         SKE    K0
         BRU    XDV1
         LDA    K1
         STA    OVIND
         CLA
         BRU    EXIT
XDV1     LDA    T1
         CLB
         RSH    23
         DIV    0,2
         BRU    EXIT
* DOUBLE-LENGTH FIXED POINT (CONVERSIONS): A:B = 48-BIT INTEGER, HIGH IN A; THE MEMORY
* OPERAND HAS ITS LOW WORD FIRST, AS A REAL. DPA ADDS, DPS SUBTRACTS (BOTH MODULO 2**48),
* DPM FORMS THE EXACT 48-BIT PRODUCT OF THE INTEGERS A AND M.
DPAH     STX    SAVX
         STA    XH
         STB    XL
         EAX*   0
         LDA    1,2
         STA    YH
         LDA    0,2
         STA    YL
         BRU    DPADD
DPSH     STX    SAVX
         STA    XH
         STB    XL
         EAX*   0
         LDA    0,2
         SKE    K0
         BRU    DPS1
         STA    YL
         LDA    1,2
         CNA
         STA    YH
         BRU    DPADD
DPS1     CNA
         STA    YL
         LDA    1,2
         EOR    K7777777
         STA    YH
* THE LOW WORDS' CARRY: ADD PUTS IT IN BIT 0 OF X, ADC ADDS IT (X IS RESTORED AT EXIT)
DPADD    LDA    XL
         ADD    YL
         CAB
         LDA    XH
         ADC    YH
         BRU    EXIT
DPMH     STX    SAVX
         EAX*   0
         MUL    0,2
         RSH    1
         BRU    EXIT
* REAL OPERAND INTO YH/YL, X INTO A:B AT XH/XL
* (THE OPERAND FETCH, REALEA, IS WRITTEN IN LINE IN THE FREQUENT POPS: A BRM AND ITS
* BRR, 4 CYCLES, LESS EACH)
FLDH     STA    XH
         STB    XL
         STX    SAVX
         CXA
         ADD    SAVX
         CAX
         EAX*   0
         LDA    1,2
         STA    YH
         LDA    0,2
         STA    YL
         BRU    FDIV
FLSH     STA    XH
         STB    XL
         STX    SAVX
         CXA
         ADD    SAVX
         CAX
         EAX*   0
         LDA    1,2
         LDB    0,2
         BRM    NEGAB
         BRU    FADDM
* INTEGER OPERAND, FLOATED INTO YH/YL
FTAH     BRM    GETI
         LDA    YH
         LDB    YL
         BRU    FADDM
FTSH     BRM    GETI
         BRM    NEGY
         LDA    YH
         LDB    YL
         BRU    FADDM
FTMH     BRM    GETI
         LDA    YH
         LDB    YL
         BRU    FMULM
FTDH     BRM    GETI
         BRU    FDIV
*
EXIT     LDX    SAVX
         ROV
         BRR    0
FZERO    CLA
         CLB
         BRU    EXIT
* ------------------------------------------------------------ OPERAND FETCH
* REALEA: X = ADDRESS OF THE 2-WORD OPERAND, THE CALLER'S X DOUBLED (KEPT IN SAVX).
* A IS LOST, B KEPT.
REALEA   DATA   0
         STX    SAVX
         CXA
         ADD    SAVX
         CAX
         EAX*   0
         BRR    REALEA
* GETI: XH/XL = A:B, YH/YL = FLOAT OF THE INTEGER OPERAND (X NOT DOUBLED).
GETI     DATA   0
         STA    XH
         STB    XL
         STX    SAVX
         EAX*   0
         LDA    0,2
         BRM    FLOATA
         STA    YH
         STB    YL
         BRR    GETI
* NEGY: YH/YL = -YH/YL.
NEGY     DATA   0
         LDA    YH
         LDB    YL
         BRM    NEGAB
         STA    YH
         STB    YL
         BRR    NEGY
* ------------------------------------------------------------ FLA  (FLOAT39.H FLA)
* Y IS TAKEN FROM MEMORY INTO A:B AND ITS EXPONENT SPLIT OFF AS IT COMES; THE OPERAND
* WITH THE LARGER EXPONENT IS HALVED INTO RH:PL AND THE OTHER SHIFTED BY 1+D, ON ONE OF
* TWO MIRRORED PATHS (NO EXCHANGE OF THE OPERANDS), THEN THE DOUBLE-LENGTH SUM.
FLAH     STX    SAVX
         STA    XH
         STB    XL
         CXA
         ADD    SAVX
         CAX
         EAX*   0
         LDA    1,2
         LDB    0,2
* A:B = Y, XH/XL = X, SAVX SET (FLS, FTA, FTS ENTER HERE)
FADDM    SKE    K0
         BRU    FAY
         LDA    XH
         LDB    XL
         BRU    EXIT
FAY      STA    YH
         STE
         STB    YL
         STX    EY
         LDA    XH
         SKE    K0
         BRU    FAX
* X = 0: THE RESULT IS Y, ITS EXPONENT PUT BACK (LDE) FROM EY
         LDB    YL
         LDX    EY
         LDE
         LDA    YH
         BRU    EXIT
* EM = EX BEFORE THE SUB: ADD AND SUB PUT THEIR CARRY INTO BIT 0 OF X (CPU.H)
FAX      LDB    XL
         STE
         STB    XL
         STX    EM
         CXA
         SUB    EY
         SKA    K4000000
         BRU    FAYL
* X HAS THE LARGER EXPONENT (OR THE SAME), A = D = EX-EY >= 0 (48 IS ENOUGH FOR RSH)
         SKG    K60
         BRU    FA4
         LDA    K60
FA4      CAX
         LDA    XH
         LDB    XL
         RSH    1
         STA    RH
         STB    PL
         LDA    YH
         LDB    YL
         RSH    1,2
         BRU    FASUM
* Y HAS THE LARGER EXPONENT: THE MIRROR IMAGE
FAYL     CNA
         SKG    K60
         BRU    FA5
         LDA    K60
FA5      CAX
         LDA    YH
         LDB    YL
         RSH    1
         STA    RH
         STB    PL
         LDA    XH
         LDB    XL
         RSH    1,2
         LDX    EY
         STX    EM
* DOUBLE-LENGTH SUM: THE LOW WORDS FIRST; ADD LEAVES THEIR CARRY IN BIT 0 OF X AND ADC
* ADDS IT TO THE HIGH WORDS (THE HALVED HIGH WORDS CANNOT OVERFLOW). RT63 ADDS SO TOO.
FASUM    STA    SH
         CBA
         ADD    PL
         CAB
         LDA    SH
         ADC    RH
* X = EM + 1 (BRX *+1 ADDS ONE AND GOES ON EITHER WAY)
FANORM   LDX    EM
         BRX    *+1
         BRM    NORM
         BRU    EXIT
* ------------------------------------------------------------ FLM  (FLOAT39.H FLM)
* THE OPERANDS ARE MADE MAGNITUDES IN LINE AS THEY ARE LOADED (Y FROM MEMORY, X FROM
* XH/XL), THEIR EXPONENTS SUMMED IN PASSING; SGN GETS THE PRODUCT'S SIGN (Y'S, FLIPPED
* FOR A NEGATIVE X). THE TWO CROSS PRODUCTS ARE SUMMED FIRST (BOTH BELOW 2**23, SO
* THEIR SUM S IS EXACT AS AN UNSIGNED WORD), THEN ONE DOUBLE-LENGTH ADD OF S TO XH*YH:
* THE SAME SUM AS TWO; ITS LOW-WORD CARRY BY ADD AND ADC, AS RT63 DOES (BENCH_RUNTIME).
FLMH     STX    SAVX
         STA    XH
         STB    XL
         CXA
         ADD    SAVX
         CAX
         EAX*   0
         LDA    1,2
         LDB    0,2
* A:B = Y, XH/XL = X, SAVX SET (FTM ENTERS HERE)
FMULM    SKE    K0
         BRU    FMY
         BRU    FZERO
FMY      STA    SGN
         STE
* X = EY + 1: BRX ADDS ONE (ALL 24 BITS) AND GOES ON EITHER WAY
         BRX    *+1
         STX    EY
         SKA    K4000000
         BRU    FMYN
FMYP     STA    YH
         CBA
         RSH    1
         ETR    K3777740
         STA    YLP
         LDA    XH
         SKE    K0
         BRU    FMX
         BRU    FZERO
FMX      LDB    XL
         STE
         CXA
         ADD    EY
         STA    T2
         LDA    XH
         SKA    K4000000
         BRU    FMXN
FMXP     STA    XH
         CBA
         RSH    1
         ETR    K3777740
         MUL    YH
         STA    C3
         LDA    XH
         MUL    YLP
         ADD    C3
         STA    C2
         LDA    XH
         MUL    YH
         RSH    1
* + S (IN C2) DOUBLE-LENGTH: ADD THE LOW WORD (ITS CARRY GOES TO BIT 0 OF X), ADC 0
         XAB
         ADD    C2
         XAB
         ADC    K0
         LDX    T2
         BRM    NORM
         SKN    SGN
         BRU    EXIT
         BRM    NEGAB
         BRU    EXIT
* A NEGATIVE OPERAND (A = HIGH, B = LOW WITH ITS EXPONENT FIELD CLEARED): THE 39-BIT
* NEGATION IN LINE (LOW 0: HIGH = -HIGH; ELSE LOW = -LOW, HIGH = NOT HIGH)
FMYN     STA    YH
         CBA
         SKE    K0
         BRU    FMYN2
         LDA    YH
         CNA
         BRU    FMYP
FMYN2    CNA
         CAB
         LDA    YH
         EOR    K7777777
         BRU    FMYP
FMXN     STA    XH
         LDA    SGN
         EOR    K4000000
         STA    SGN
         CBA
         SKE    K0
         BRU    FMXN2
         LDA    XH
         CNA
         BRU    FMXP
FMXN2    CNA
         CAB
         LDA    XH
         EOR    K7777777
         BRU    FMXP
* ------------------------------------------------------------ FLD  (FLOAT39.H FLD)
FDIV     LDA    YH
         SKE    K0
         BRU    FD1
         LDA    K1
         STA    OVIND
         LDA    XH
         SKA    K4000000
         BRU    FDOVN
         LDA    K3777777
         LDB    K7777737
         BRU    EXIT
FDOVN    LDA    K4000000
         LDB    K1377
         BRU    EXIT
FD1      LDA    XH
         SKE    K0
         BRU    FD2
         BRU    FZERO
FD2      BRM    MAGS
         LDA    XH
         LDB    XL
         RSH    1
         DIV    YH
         STA    Q1
         STB    R1
         MUL    YLP
         STA    T1
* T = R - A(Q*ML) LIES IN (-2**23, 2**23): DIVIDE T/2 SO THAT DIV CANNOT OVERFLOW,
* THEN P = Q*2**24 + 4*Q2 (RSH 22 FORMS 4*Q2 DOUBLE-LENGTH, ITS HIGH PART -2..1)
         LDA    R1
         SUB    T1
         CLB
         RSH    1
         DIV    YH
         CLB
         RSH    22
         STB    T1
         ADD    Q1
         STA    RH
         LDA    EX
         SUB    EY
         ADD    K1
         STA    T2
         LDX    T2
         LDA    RH
         LDB    T1
         BRM    NORM
         SKN    SGN
         BRU    EXIT
         BRM    NEGAB
         BRU    EXIT
* MAGS (FOR FLD): SGN = SIGN OF THE QUOTIENT; XH/XL, YH/YL MADE POSITIVE; EX, EY THE
* EXPONENTS, XL/YL THE LOW FRACTIONS ONLY; XLP/YLP THEM AS POSITIVE WORDS (BITS 1-15).
MAGS     DATA   0
         LDA    XH
         EOR    YH
         STA    SGN
         LDB    XL
         STE
         STX    EX
         LDA    XH
         SKA    K4000000
         BRU    MGXN
         CBA
         BRU    MGXL
* X NEGATIVE: THE 39-BIT NEGATION IN LINE (LOW FRACTION 0: HIGH = -HIGH; ELSE
* LOW = -LOW, HIGH = NOT HIGH)
MGXN     CBA
         SKE    K0
         BRU    MGXN2
         LDA    XH
         CNA
         STA    XH
         CLA
         BRU    MGXL
MGXN2    LDA    XH
         EOR    K7777777
         STA    XH
         CBA
         CNA
MGXL     STA    XL
         RSH    1
         ETR    K3777740
         STA    XLP
         LDB    YL
         STE
         STX    EY
         LDA    YH
         SKA    K4000000
         BRU    MGYN
         CBA
         BRU    MGYL
MGYN     CBA
         SKE    K0
         BRU    MGYN2
         LDA    YH
         CNA
         STA    YH
         CLA
         BRU    MGYL
MGYN2    LDA    YH
         EOR    K7777777
         STA    YH
         CBA
         CNA
MGYL     STA    YL
         RSH    1
         ETR    K3777740
         STA    YLP
         BRR    MAGS
* ------------------------------------------------------------ NORMALISE
* NORM: A:B = 48-BIT VALUE P (EXPONENT FIELD PART OF IT), X = EXPONENT E. RETURNS THE
* REAL IN A:B (FLOAT39.H NORMALISE): NOD, TRUNCATE TO 39 BITS, -1.0 TO -0.5*2, RANGE.
NORM     DATA   0
         NOD    48
         SKE    K0
         BRU    NM1
         CLB
         BRR    NORM
* B'S EXPONENT FIELD NEED NOT BE CLEARED: LDE BELOW REPLACES EXACTLY THOSE 9 BITS
NM1      SKE    K4000000
         BRU    NM2
         SKB    K7777700
         BRU    NM2
         CXA
         ADD    K1
         CAX
         LDA    K6000000
NM2      STA    NT
         CXA
         SKG    K377
         BRU    NM3
         LDA    K1
         STA    OVIND
         LDA    NT
         SKA    K4000000
         BRU    NMOVN
         LDA    K3777777
         LDB    K7777737
         BRR    NORM
NMOVN    LDA    K4000000
         LDB    K1377
         BRR    NORM
NM3      SKG    KM401
         BRU    NMZERO
         LDA    NT
         LDE
         BRR    NORM
NMZERO   CLA
         CLB
         BRR    NORM
* NEGAB: A:B = -A:B (39-BIT TWO'S COMPLEMENT, EXPONENT KEPT; EXACT).
NEGAB    DATA   0
         SKE    K0
         BRU    NG1
         BRR    NEGAB
NG1      STA    NH
         CBA
         ETR    K7777700
         SKE    K0
         BRU    NG2
         LDA    NH
         CNA
         BRR    NEGAB
NG2      CNA
         STA    NT
         CBA
         ETR    K777
         MRG    NT
         CAB
         LDA    NH
         EOR    K7777777
         BRR    NEGAB
* FLOATA: A:B = FLOAT(A), EXACT.
FLOATA   DATA   0
         CLB
         LDX    K27
         BRM    NORM
         BRR    FLOATA
* FIXAB: A = FIX(A:B), TRUNCATION TOWARDS ZERO; E > 23 SETS THE INDICATOR.
FIXAB    DATA   0
         SKE    K0
         BRU    FX1
         BRR    FIXAB
FX1      STA    FXH
         STE
         CXA
         SKG    K0
         BRU    FXZERO
         SKG    K27
         BRU    FX2
         LDA    K1
         STA    OVIND
         LDA    FXH
         SKA    K4000000
         BRU    FXOVN
         LDA    K3777777
         BRR    FIXAB
FXOVN    LDA    K4000000
         BRR    FIXAB
FXZERO   CLA
         BRR    FIXAB
FX2      STA    T1
         LDA    K27
         SUB    T1
         STA    T1
         LDA    FXH
         SKA    K4000000
         BRU    FXNEG
         LDX    T1
         RSH    0,2
         BRR    FIXAB
FXNEG    BRM    NEGAB
         LDX    T1
         RSH    0,2
         CNA
         BRR    FIXAB
* ------------------------------------------------------------ WORKING CELLS
SAVX     DATA   0
XH       DATA   0
XL       DATA   0
YH       DATA   0
YL       DATA   0
EX       DATA   0
EY       DATA   0
EM       DATA   0
SH       DATA   0
PL       DATA   0
RH       DATA   0
C2       DATA   0
C3       DATA   0
XLP      DATA   0
YLP      DATA   0
SGN      DATA   0
Q1       DATA   0
R1       DATA   0
T1       DATA   0
T2       DATA   0
NT       DATA   0
NH       DATA   0
FXH      DATA   0
XR       DATA   0
* ------------------------------------------------------------ CONSTANTS (NO LITERAL POOL:
* IT WOULD FOLLOW THE LAST, ABSOLUTE, SECTION)
K0       DATA   0
K1       DATA   1
K1377    DATA   01377
K27      DATA   23
K377     DATA   255
K3777740 DATA   037777400
K3777777 DATA   037777777
K4000000 DATA   040000000
K60      DATA   48
K6000000 DATA   060000000
K777     DATA   0777
K7777700 DATA   077777000
K7777737 DATA   077777377
K7777777 DATA   077777777
KM401    DATA   -257
* ------------------------------------------------------------ LOW MEMORY
         AORG   017
OVIND    DATA   0
* ------------------------------------------------------------ POP VECTOR (0100-0157)
         AORG   0104
         BRU    XSTH
         BRU    FSTH
         AORG   0107
         BRU    STDH
         AORG   0122
         BRU    LTFH
         BRU    LTXH
         AORG   0125
         BRU    LDPH
         BRU    FTAH
         AORG   0131
         BRU    FLAH
         BRU    FTSH
         AORG   0135
         BRU    FLSH
         BRU    FTMH
         AORG   0140
         BRU    XMPH
         BRU    FLMH
         BRU    FTDH
         AORG   0144
         BRU    XDVH
         BRU    FLDH
         AORG   0147
         BRU    FLNH
         AORG   0153
         BRU    DPSH
         BRU    DPAH
         BRU    DPMH
         END
