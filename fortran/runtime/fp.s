* FP.S -- THE FLOATING-POINT, CONVERSION AND INTEGER POPS OF THE FORTRAN II RUN-TIME.
*
* EXAMPLE: A:B = 1.5 (A=30000000 B=00000001), Y = 2.5 AT 3000 (00000002 24000000):
*     FLM 3000  GIVES A=36000000 B=00000003 (3.75); FLS 3000 ON 1.0 GIVES
*     A=40000000 B=00000001 (-1.0 * 2**1: A FRACTION OF -1.0 IS LEFT AS IT IS).
*
* WHAT THEY DO IS WHAT THE 1963 SDS RUN-TIME'S POPS DO (RT63, ../SHARED/SDS-SOFTWARE
* FRUN.BO, REPAIRED AS ../SHARED/REFERENCE/RT63-ARITHMETIC.MD SAYS), MEASURED ON THE
* EMULATED 920: SAME A, B, X AND INDICATOR FOR EVERY OPERAND, AND THE SAME 920 TIME
* (TESTS/FORTRAN/ORIGINAL_TEST.CPP RUNS BOTH SIDE BY SIDE). FORTRAN/FLOAT39.CPP IS THE
* C++ TWIN (TESTS/FORTRAN/RUNTIME_TEST.CPP). IN SHORT (FLOAT39.H HAS THE DETAIL):
*   FLA/FLS  THE OPERAND WITH THE SMALLER EXPONENT IS SHIFTED RIGHT BY THE DIFFERENCE (39
*            FROM 64 UP), ITS BITS BELOW 2**-38 CLEARED; THE 48-BIT SUM IS EXACT; AN
*            OVERFLOWED SUM IS HALVED, ANY OTHER NORMALISED BY NOD (UP TO 38 PLACES).
*   FLM      2*XH*YH + 4*(HIGH(XL'*YH) + HIGH(YL'*XH)), XL' YL' THE LOW FRACTIONS /4
*            MADE POSITIVE; XL*YL DROPPED; NOD UP TO 4 PLACES.
*   FLD      Q,R = (X/4) / YH;  Q2 = (R/2 - Q*YL') / YH;  Q*2**24 + 4*Q2, NOD 4.
*   FLN      EXACT; -(-1.0*2**E) = 0.5*2**(E+1).  FLOAT: NOD 23 FROM EXPONENT 23.
*   FIX      TRUNCATION TOWARDS ZERO; AN EXPONENT BELOW 0 OR ABOVE 23 GIVES 0.
*   RANGE    AN EXPONENT ABOVE 255 SETS THE INDICATOR (017 = 40000000) AND GIVES THE
*            LARGEST MAGNITUDE (-1.0*2**255 WHEN NEGATIVE); BELOW -256 GIVES 0 -- AS
*            DECIDED FROM THE EXPONENT'S LOW 9 BITS (A FIELD OF -256..-2 IS OVERFLOW), SO
*            THAT A QUOTIENT'S EXPONENT OF 511 OR MORE COMES OUT 0.
* REAL = 2 WORDS, LOW WORD (15 FRACTION BITS + EXPONENT IN BITS 15-23) AT THE LOWER
* ADDRESS, A:B = HIGH:LOW (FORTRAN2.MD 4.2). ENTRY: LOCATION 0 HOLDS THE MARK, EAX* 0
* GIVES THE OPERAND ADDRESS; THE REAL-OPERAND POPS DOUBLE X FIRST (2-WORD ELEMENTS).
* EVERY HANDLER RETURNS WITH X AS IT CAME (BRR 0: OV AS THE MARK HAD IT, OR SET IF THE
* HANDLER SET IT). THE POPS THAT NEED ANOTHER POP (FIX CALLS FLN; LTX LDP; FTX FLA..)
* KEEP THE MARK IN A CELL ACROSS IT, AS THE 1963 CODE DOES.
*
* KNOWN INACCURACIES: NONE KNOWN AGAINST RT63 IN WHAT THEY LEAVE (ITS OWN HABITS KEPT:
* XDV BY ZERO RETURNS THE 920'S DIV OVERFLOW RESULT WITH OV SET AND NO INDICATOR; XMP
* KEEPS THE LOW 24 BITS). FLA AND FLS ARE ONE CYCLE QUICKER: RT63'S EXIT TESTS OV ONCE
* MORE, TO REACH ITS OUT-OF-RANGE CODE, WHICH HERE IS REACHED BY A BRANCH (FAOR). THE
* DOUBLE-LENGTH SUMS NEED ADD'S CARRY IN BIT 0 OF X (CPUCONFIG::CARRY_INTO_X0).
*
         IDENT  FP
         DEF    FIXAB,FLOATA
LDP      POPD   0125
STD      POPD   0107
FLA      POPD   0131
FLS      POPD   0135
FLM      POPD   0141
FLD      POPD   0145
FLN      POPD   0147
* ------------------------------------------------------------ LOAD, STORE, INTEGERS
* LDP/STD: X DOUBLED FOR THE ADDRESS ONLY.
LDPH     STX    SAVX
         CXA
         ADD    SAVX
         CAX
         EAX*   0
         LDA    1,2
         LDB    0,2
         LDX    SAVX
         BRR    0
STDH     STX    SAVX
         STA    XH
         CXA
         ADD    SAVX
         CAX
         LDA    XH
         EAX*   0
         STA    1,2
         STB    0,2
         LDX    SAVX
         BRR    0
* XMP: MUL GIVES 2*A*M IN A:B; HALVED, THE LOW 24 BITS OF THE PRODUCT ARE IN B, SO XAB.
XMPH     MUL*   0
         RSH    1
         XAB
         BRR    0
* XDV: A AS A DOUBLE-LENGTH INTEGER (MUL BY 1: A:B = 2*A), THEN DIV; REMAINDER IN B.
XDVH     MUL    K1
         DIV*   0
         BRR    0
* DPA/DPS: A:B +- M, 48 BITS (THE MEMORY OPERAND LOW WORD FIRST, AS A REAL); THE LOW
* WORDS' CARRY GOES THROUGH BIT 0 OF X (ADD/SUB) TO ADC/SUC.
DPAH     STX    SAVX
         EAX*   0
         XAB
         ADD    0,2
         XAB
         ADC    1,2
         LDX    SAVX
         BRR    0
DPSH     STX    SAVX
         EAX*   0
         XAB
         SUB    0,2
         XAB
         SUC    1,2
         LDX    SAVX
         BRR    0
* DPM: A:B * M AS 48-BIT FRACTIONS, THE HIGH 48 BITS: 2*AH*MH + 4*(HIGH(AL'*MH) +
* HIGH(ML'*AH)), AL' AND ML' THE LOW WORDS /4 MADE POSITIVE, AL*ML DROPPED (USED BY THE
* 1965 LIBRARY'S EXP, ALOG, SIN, COS, ATAN). A RESULT OF -1.0 (ONLY (-1)*(-1)) IS
* RECOGNISED AND LEFT AS IT IS, AS IN THE 1963 ROUTINE.
DPMH     STX    SAVX
         EAX*   0
         STA    DAH
         BAC
         RCY    2
         MUL    1,2
         STA    DCR
         LDA    0,2
         LRSH   2
         MUL    DAH
         ADD    DCR
         MUL    K2
         STB    DCR
         XMA    DAH
         MUL    1,2
         XAB
         ADD    DCR
         XAB
         ADC    DAH
         LDX    SAVX
         SKG    KSIGN
         SKB    KONES
         BRR    0
         BRR    0
* ------------------------------------------------------------ FLM
* THE EXPONENTS ARE SUMMED IN EX WHILE THE TWO CROSS PRODUCTS ARE FORMED (XL' * YH,
* YL' * XH); THEIR SUM TIMES 4 (MUL BY 2 INTO A:B) IS ADDED TO XH*YH DOUBLE LENGTH.
FLMH     STX    SAVX
         STA    XH
         CXA
         STE
         STX    EX
* X = XL (FRACTION BITS), B = 0; A = 2 * THE CALLER'S X BY A ROTATION, THEN INTO X
         RCH    022
         LCY    1
         XXA
         EAX*   0
         LRSH   2
         MUL    1,2
         STA    CROSS
         LDA    0,2
* B = THE OPERAND'S ADDRESS; X = EY AND A = YL WITHOUT IT (RCH 0501)
         CXB
         RCH    0501
         XXA
         ADM    EX
* A = YL, X = THE ADDRESS AGAIN, B = 0 (RCH 0222)
         RCH    0222
         LRSH   2
         MUL    XH
         ADD    CROSS
         MUL    K2
         STB    CROSS
         XMA    XH
         MUL    1,2
         XAB
         ADD    CROSS
         XAB
         ADC    XH
         LDX    EX
* A HIGH WORD OF 0 OR -1.0 WITH NO LOW FRACTION BITS: 0 AS IT IS, -1.0 ROTATED
         SKA    K3777777
         BRU    FMEND
         SKB    KFRLO
         BRU    FMEND
         SKE    KSIGN
         BRU    FMRET
         RCY    1
         BRX    FMEND
         BRU    FMEND
* ------------------------------------------------------------ FLD
FLDH     STX    SAVX
         STA    XH
         CXA
         STE
         STX    EX
* A:B = XH:XL WITHOUT THE EXPONENT, X = 2 * THE CALLER'S X (RCH 0450 AFTER THE ROTATION)
         RCH    022
         LCY    1
         LDB    XH
         RCH    0450
         EAX*   0
         RSH    2
         DIV    1,2
         OVT
         BRU    FDOV
         STA    CROSS
* R/2 INTO XH; THE EXPONENT EX - EY + 2 INTO EX
         BAC
         RSH    1
         STA    XH
         LDB    0,2
         CXA
         STE
         XXA
         CNA
         ADD    K2
         ADM    EX
* -YL' * Q, + R/2, / YH: THE SECOND QUOTIENT, TIMES 4 DOUBLE LENGTH, PLUS Q * 2**24
         BAC
         RCY    2
         CNA
         MUL    CROSS
         ADD    XH
         DIV    1,2
         MUL    K2
         ADD    CROSS
         LDX    EX
         SKA    KONES
         BRU    FMEND
         BRU    FMRET
* A DIV OVERFLOW (A DIVISOR OF 0 AMONG THEM): OVERFLOW WITH THE QUOTIENT'S SIGN
FDOV     LDA    XH
         EOR    1,2
         BRU    FAOVF
* ------------------------------------------------------------ FLN
* A LOW FRACTION OF ZERO: THE HIGH WORD IS NEGATED ALONE; ONLY IF THAT GIVES +-0.5 OR
* -1.0 (OR 0) IS IT LOOKED AT AGAIN (-1.0 IS HALVED, EXPONENT + 1, THROUGH THE RANGE
* TEST). OTHERWISE LOW = -LOW, HIGH = NOT HIGH, THE EXPONENT PUT BACK.
FLNH     STX    SAVX
         SKB    KFRLO
         BRU    FN2
         CNA
         SKE    K0
         SKA    K1777777
         BRR    0
         STE
         SKE    KSIGN
         BRU    FMEND
         RCY    1
         BRX    FMRNG
* ------------------------------------------------------------ END OF FLM, FLD, FLN
* A:B = THE RESULT, X = ITS EXPONENT: NOD 4, THE RANGE TEST, LDE
FMEND    NOD    4
FMRNG    XXA
         SKG    K377
         SKG    KM401
         BRU    FAOUT
         XXA
FMLDE    LDE
FMRET    LDX    SAVX
         BRR    0
* THE LOW FRACTION NOT ZERO
FN2      STE
         XAB
         CNA
         XAB
         EOR    KONES
         BRU    FMLDE
* ------------------------------------------------------------ FLA, FLS
* X IS KEPT IN XH:XL (THE LOW WORD WITH ITS EXPONENT), EX = ITS EXPONENT
FLAH     STX    SAVX
         STA    XH
         CXA
         STB    XL
         STE
         STX    EX
         ADD    SAVX
         RCH    0401
         EAX*   0
* A = 0 NOW: A ZERO OPERAND IS ONE WHOSE HIGH WORD IS 0
         SKE    1,2
         BRU    FA1
         CLR
         BRU    FAYSUM
FA1      SKE    XH
         BRU    FA2
         CLR
         BRU    FAXSUM
* D = EY - EX: SHIFT X (D >= 0) OR Y (D < 0); FROM 64 UP THE SHIFT IS 39
FA2      CXA
         LDB    0,2
         STE
         XXA
         SUB    EX
         SKG    KONES
         BRU    FAYSH
         SKA    KM100
         LDA    K47
         XMA    XH
         LDB    XL
* RSH* XH: A:B SHIFTED RIGHT BY THE COUNT IN XH (THE ASSEMBLER HAS NO INDIRECT SHIFT)
         DATA   06640000+XH
         XAB
* A = X'S ALIGNED LOW WORD, B = ITS HIGH WORD; THE RESULT'S EXPONENT IS EY, CARRIED IN
* THE LOW WORD'S FIELD THROUGH THE SUM (THE OPERAND'S LOW WORD BRINGS IT)
FAXSUM   SKN    SUBF
         BRU    FAXADD
* X - Y: THE FIELD IS SET TO ONES SO THAT THE SUBTRACTION OF EY BORROWS NOTHING, THEN
* COMPLEMENTED BACK TO EY
         MRG    K777
         SUB    0,2
         EOR    K777
         XAB
         SUC    1,2
         BRU    FAEND
* X + Y: X'S SHIFTED-IN BITS BELOW 2**-38 CLEARED FIRST
FAXADD   RCH    0101
         ADD    0,2
         XAB
         ADC    1,2
* THE SUM: X = ITS EXPONENT FROM THE FIELD; AN OVERFLOWED SUM IS HALVED WITH ITS SIGN
* PUT RIGHT AND THE EXPONENT RAISED (NOT NORMALISED FURTHER)
FAEND    STE
         OVT
         BRU    FAHALF
         NOD    38
         SKA    KONES
         BRU    FA5
         CLX
FA5      XXA
         SKG    KM401
FAOUT    BRU    FAOR
FA7      XXA
* LDE AND X = 0 (RCH 0140 WITH THE TAG); SUBF CLEARED
FA8      RCH    0140,2
         STX    SUBF
         LDX    SAVX
         BRR    0
FAHALF   RSH    1
         EOR    KSIGN
         BRX    FA8
         XXA
         SKG    K377
         BRU    FA7
         BRU    FAOR
* OUT OF RANGE (A = THE EXPONENT, X = THE HIGH WORD): THE EXPONENT'S LOW 9 BITS ARE
* STORED AS USUAL, AND THEN THE STORED FIELD DECIDES: -256..-2 OVERFLOW, ELSE 0
FAOR     XXA
         RCH    0140,2
         STX    SUBF
         LDX    SAVX
         ROV
FARANG   STE
         BRX    FAOVF
         CLR
         LDX    SAVX
         BRR    0
* OVERFLOW: INDICATOR 017 = 40000000; A:B = THE LARGEST MAGNITUDE OF A'S SIGN
FAOVF    LDX    KSIGN
         STX    OVIND
         EOR    KSIGN
         RSH    39
         EOR    KSIGN
         EAX    0377
         BRU    FA8
* EY < EX: Y SHIFTED RIGHT, ITS LOW 9 BITS CLEARED; EX IS IN XL'S FIELD
FAYSH    CNA
         SKA    KM100
         LDA    K47
         LDX    1,2
         XXA
         RSH    0,2
         RCH    0102
FAYSUM   SKN    SUBF
         BRU    FAYADD
         XMA    XH
         XAB
         XMA    XL
         SUB    XL
         XAB
         SUC    XH
         BRU    FAEND
FAYADD   XAB
         ADD    XL
         XAB
         ADC    XH
         BRU    FAEND
* FLS: THE FLAG SUBF IS MADE NEGATIVE (X'S HIGH WORD OR ITS COMPLEMENT) AND FLA'S BODY
* SUBTRACTS; FLA'S EXIT CLEARS IT AGAIN.
FLSH     STA    SUBF
         SKA    KSIGN
         BRU    FLAH
         EOR    KONES
         XMA    SUBF
         BRU    FLAH
* ------------------------------------------------------------ FIX AND FLOAT
* FIXAB: A = FIX(A:B) (BRM). THE MAGNITUDE (FLN, THE MARK IN 0 KEPT ACROSS IT) SHIFTED
* RIGHT 23-E, THE SIGN PUT BACK; E < 0, E > 23 GIVE 0. X KEPT, B IS LEFT OVER.
FIXAB    DATA   0
         STX    FXX
         STA    FXS
         LDX    0
         SKA    KSIGN
         FLN    0
         STX    0
         SKB    K400
         BRU    FXZERO
         SKB    K300
         BRU    FXZERO
         STE
         STA    FXH
         CXA
         CNA
         ADD    K27
         SKG    KONES
         BRU    FXZERO
         CAX
         LDA    FXH
         RSH    0,2
         BRU    FXSGN
FXSGN    SKN    FXS
         BRU    FXOUT
         CNA
FXOUT    LDX    FXX
         BRR    FIXAB
FXZERO   CLR
         BRU    FXSGN
* FLOATA: A:B = FLOAT(A) (BRM): NOD UP TO 23 PLACES FROM EXPONENT 23, X KEPT.
FLOATA   DATA   0
         STX    FXX
         CLB
         EAX    23
         NOD    23
         LDE
         LDX    FXX
         BRR    FLOATA
* ------------------------------------------------------------ FIX/FLOAT POPS
* LTX: LDP THROUGH THE MARK (KEPT IN MARK), THEN FIX. XST: FIX, STORED THROUGH THE
* MARK. LTF: FLOAT OF THE INTEGER OPERAND. FST: FLOAT OF A, STD THROUGH THE MARK.
LTXH     LDA    0
         STA    MARK
         LDP*   MARK
         BRM    FIXAB
         BRR    MARK
XSTH     STX    XSTX
         LDX    0
         STX    MARK
         BRM    FIXAB
         LDX    XSTX
         STA*   MARK
         BRR    MARK
LTFH     LDA*   0
         BRM    FLOATA
         BRR    0
FSTH     LDB    0
         STB    MARK
         CLB
         BRM    FLOATA
         STD*   MARK
         BRR    MARK
* FTA, FTM: FLOAT(M) + X, FLOAT(M) * X (X KEPT IN FTX). FTS, FTD: X - FLOAT(M),
* X / FLOAT(M), FLOAT(M) KEPT IN FTM.
FTAH     STB    FTX
         STA    FTX+1
         LDA    0
         STA    MARK
         LDA*   0
         BRM    FLOATA
         FLA    FTX
         BRR    MARK
FTMH     STB    FTX
         STA    FTX+1
         LDA    0
         STA    MARK
         LDA*   0
         BRM    FLOATA
         FLM    FTX
         BRR    MARK
FTSH     STB    FTX
         STA    FTX+1
         LDA    0
         STA    MARK
         LDA*   0
         BRM    FLOATA
         STD    FTM
         LDP    FTX
         FLS    FTM
         BRR    MARK
FTDH     STB    FTX
         STA    FTX+1
         LDA    0
         STA    MARK
         LDA*   0
         BRM    FLOATA
         STD    FTM
         LDP    FTX
         FLD    FTM
         BRR    MARK
* ------------------------------------------------------------ WORKING CELLS
SAVX     DATA   0
SUBF     DATA   0
* XH IS ALSO FLA'S SHIFT COUNT, REACHED BY AN INDIRECT RSH, WHICH NEEDS AN ABSOLUTE
* ADDRESS: A LOW-MEMORY CELL, 012 AS IN THE 1963 RUN-TIME
XH       EQU    012
XL       DATA   0
EX       DATA   0
CROSS    DATA   0
DAH      DATA   0
DCR      DATA   0
FXX      DATA   0
FXS      DATA   0
FXH      DATA   0
XSTX     DATA   0
MARK     DATA   0
FTX      DATA   0,0
FTM      DATA   0,0
* ------------------------------------------------------------ CONSTANTS (NO LITERAL POOL:
* IT WOULD FOLLOW THE LAST, ABSOLUTE, SECTION)
K0       DATA   0
K1       DATA   1
K2       DATA   2
K27      DATA   23
K47      DATA   39
K300     DATA   0300
K377     DATA   255
K400     DATA   0400
K777     DATA   0777
K1777777 DATA   017777777
K3777777 DATA   037777777
KSIGN    DATA   040000000
KFRLO    DATA   077777000
KM100    DATA   077777700
KM401    DATA   -257
KONES    DATA   077777777
* ------------------------------------------------------------ LOW MEMORY
         AORG   017
OVIND    DATA   0
* FIX AND FLOAT FOR THE LIBRARY (BRM* 0266, BRM* 0267), AS THE 1963 RUN-TIME HAS THEM
         AORG   0266
         DATA   FIXAB,FLOATA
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
