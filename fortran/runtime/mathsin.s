* MATHSIN.S -- COS, COSF, SIN, SINF IN FIXED POINT, AS THE 1965-66 LIBRARY'S COS DECK
* COMPUTES THEM: SAME BITS, SAME REGISTERS, SAME 920 TIME (TESTS/FORTRAN/ORIGINAL_TEST.CPP);
* TWIN: FORTRAN/FLOAT39.CPP SINCOS().
*
* EXAMPLE: SIN(1.0) = 0.841470984808, COS(1.0) = 0.540302305868.
*
* CALLED AS FFA X; BRM SIN (OR COS); EAX* 074 IS THE ARGUMENT'S ADDRESS.
*  T = X / 2PI (FLD), AS A FIXED-POINT FRACTION OF A TURN (COS ADDS A QUARTER TURN FIRST),
*  SHIFTED BY ITS EXPONENT (SCSHFT: THE SKD DIFFERENCE, AT MOST 48), THE REST OF THE
*  EXPONENT KEPT IN SCE;
*  ITS THREE LEADING BITS, THE OCTANT, CHOOSE (EXU THROUGH SCOCT): OCTANTS 0 AND 7 T
*  ITSELF, 3 AND 4 HALF A TURN LESS T, INTO THE SINE POLYNOMIAL T * P(T**2) (DPM, EACH
*  LEVEL SHIFTED BY TWICE THE EXPONENT); 1, 2, 5, 6 THE COSINE POLYNOMIAL (SCCOSP) OF T
*  -+ A QUARTER TURN, NEGATED FOR 5 AND 6; NOD AND THE EXPONENT.
*  AFTER THE REDUCTION A T WITH AN EXPONENT ABOVE 0 GIVES 0.70710678 (NO DIGITS LEFT).
* X IS KEPT. SIN RETURNS THROUGH COS'S LINK WORD.
*
* KNOWN INACCURACIES: NONE AGAINST THE 1965-66 DECK.
         IDENT  COS
         DEF    COS,COSF,SIN,SINF
DPM      POPD   0155
FLD      POPD   0145
COS      DATA   0
         STX    SCSX
         EAX*   074
         LDA    1,2
         LDB    0,2
         FLD    SC2PI
* + A QUARTER TURN: T TO FIXED POINT (1.0 = HALF A TURN) BY ITS EXPONENT, + 0.5
         SKD    KONES
         BRU    SCC1
         BRM    SCSHFT
         RSH    0,2
         BRU    SCC2
SCC1     BRM    SCSHFT
         LSH    0,2
SCC2     ADD    KHALF
         LDX    KONES
         LDE
         BRU    SCJOIN
* SCSHFT: X = THE SKD DIFFERENCE'S LOW 9 BITS, THE SHIFT (ABOVE 48: A = B = 0, NO SHIFT);
* A = THE HIGH WORD THAT WAS IN X; B'S EXPONENT FIELD CLEARED
SCSHFT   DATA   0
         XXA
         ETR    K777
         SKG    K48
         BRU    SCS1
         RCH    03,2
SCS1     XXA
         RCH    0102
         BRR    SCSHFT
SIN      DATA   0
         STX    SCSX
         EAX*   074
         LDA    SIN
         STA    COS
         LDA    1,2
         LDB    0,2
         FLD    SC2PI
         RCH    0120
SCJOIN   STX    SCE
         SKD    KONES
         BRU    SCBIG
         XMA    SCE
         ADD    K3
         XMA    SCE
         STA    SCTH
         STB    SCTL
         BRM    SCSHFT
         RSH    0,2
* THE OCTANT: THE THREE LEADING BITS INTO X (B = 0, ROTATED IN), A = T AGAIN
SCOCTS   STA    SCSH
         RCH    022
         LCY    3
         XXB
         LDA    SCSH
         EXU    SCOCT,2
SCBIG    BRM    SCSHFT
         LSH    0,2
         STA    SCTH
         STB    SCTL
         LDX    K2
         STX    SCE
         BRU    SCOCTS
SCOCT    BRU    SCT
         BRU    SCQ12
         BRU    SCQ12
         BRU    SCQ34
         BRU    SCQ34
         BRU    SCQ56
         BRU    SCQ56
         BRU    SCT
* OCTANTS 3, 4: HALF A TURN LESS T (THE LOW WORD NEGATED, THE HIGH COMPLEMENTED)
SCQ34    XAB
         EOR    KONES
         ADD    K1
         XAB
         EOR    KMAG
         ADC    K0
         BRU    SCSINE
* OCTANTS 5, 6: THE COSINE POLYNOMIAL OF T + A QUARTER TURN, NEGATED DOUBLE LENGTH
SCQ56    ADD    KHALF
         BRM    SCCOSP
         XAB
         CNA
         XAB
         SKB    KONES
         ADD    K1
         CNA
SCNORM   LDX    K1
SCFIN    NOD    32
         LDE
SCOUT    LDX    SCSX
         BRR    COS
SCT      LDA    SCTH
         LDB    SCTL
* THE SINE POLYNOMIAL; AN EXPONENT ABOVE 0 LEFT: THE DECK'S CONSTANT
SCSINE   LDX    SCE
         NOD    24
         XXA
         SKG    K0
         BRU    SCS2
         LDA    SCR2+1
         LDB    SCR2
         LDX    SCSX
         BRR    COS
SCS2     XXA
         STA    SCTH
         STB    SCTL
         STX    SCE
         CXA
         ADD    SCE
         CNA
         SKG    K48
         BRU    SCS3
* TWICE THE EXPONENT BEYOND 48: ONLY THE LINEAR TERM (ENTERED AT ITS ADD, A = B = 0)
         RCH    03
         BRU    SCLAST
SCS3     CAX
         LDA    SCTH
         DPM    SCTL
* T**2 OF -1.0 (ONLY -1.0 SQUARED) IS MADE THE LARGEST POSITIVE FRACTION
         SKG    KSIGN
         SKB    KONES
         BRU    SCS4
         EOR    KONES
         LDB    KONES
SCS4     STA    SCWH
         STB    SCWL
         DPM    SCS+8
         RSH    0,2
         XAB
         ADD    SCS+6
         XAB
         ADC    SCS+7
         DPM    SCWL
         RSH    0,2
         XAB
         ADD    SCS+4
         XAB
         ADC    SCS+5
         DPM    SCWL
         RSH    0,2
         XAB
         ADD    SCS+2
         XAB
         ADC    SCS+3
         DPM    SCWL
         RSH    0,2
         XAB
SCLAST   ADD    SCS
         XAB
         ADC    SCS+1
         DPM    SCTL
         LDX    SCE
         BRU    SCFIN
* OCTANTS 1, 2: THE COSINE POLYNOMIAL OF T - A QUARTER TURN
SCQ12    SUB    KHALF
         BRM    SCCOSP
         BRU    SCNORM
* SCCOSP: U = 2 * A:B, W = U**2; C0 + W(C1 + W(C2 + W(C3 + W(C4 + W C5)))) BY DPM
SCCOSP   DATA   0
         LSH    1
         STA    SCTH
         STB    SCTL
         DPM    SCTL
         STA    SCWH
         STB    SCWL
         DPM    SCC+10
         XAB
         ADD    SCC+8
         XAB
         ADC    SCC+9
         DPM    SCWL
         XAB
         ADD    SCC+6
         XAB
         ADC    SCC+7
         DPM    SCWL
         XAB
         ADD    SCC+4
         XAB
         ADC    SCC+5
         DPM    SCWL
         XAB
         ADD    SCC+2
         XAB
         ADC    SCC+3
         DPM    SCWL
         XAB
         ADD    SCC
         XAB
         ADC    SCC+1
         BRR    SCCOSP
COSF     EQU    COS
SINF     EQU    SIN
K0       DATA   0
K1       DATA   1
K2       DATA   2
K3       DATA   3
K48      DATA   48
K777     DATA   0777
KHALF    DATA   020000000
KMAG     DATA   037777777
KSIGN    DATA   040000000
KONES    DATA   077777777
SC2PI    DATA   024210003,031103755
SCR2     DATA   046377000,026501171
* THE SINE POLYNOMIAL'S COEFFICIENTS, LOW WORD FIRST, LOWEST ORDER FIRST
SCS      DATA   024203215,031103755,043335130,075325041,073217644,050632
         DATA   015675342,077777315,045521115,2
* THE COSINE POLYNOMIAL'S
SCC      DATA   077777670,017777777,066205536,054205414,01644416,04036037
         DATA   021370074,077525054,017301301,07417,061565706,077777627
SCSX     DATA   0
SCE      DATA   0
SCTL     DATA   0
SCTH     DATA   0
SCSH     DATA   0
SCWL     DATA   0
SCWH     DATA   0
         END
