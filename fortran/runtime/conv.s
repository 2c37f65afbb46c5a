* conv.s -- decimal conversions of the run-time: F, E, I, A output and input (fortran2.md 3.5)
*
* Worked example: FOUT with A:B = 60.0 (words 00000007 36000000) and FW = 12, FD = 6:
* t = 60 * 10**6 + 0.5; hi = FIX(t / 10**6) = 60, lo = FIX(t - 60 * 10**6) = 0;
* digits 60 000000, the point 6 from the right, right-justified: `   60.000000`.
*
* The algorithms are those of the C++ twin (fortran/float39.h "F output", "E output",
* "Decimal input"; fortran2.md 11 #1) and use the same POP sequence with the same
* constants, so the digits are identical: 10**n is the FLM product of 10, 10**2, 10**4,
* ... 10**64 over the bits of n, starting from 1.0; the digits of FLOOR(t) come from
* hi = FIX(t / 10**6) and lo = FIX(t - FLOAT(hi) * 10**6).
*
* The scale factor nP multiplies an F output value by 10**n (-nP divides) before the
* conversion; E output and input ignore it.
*
* Known inaccuracies: an F number beyond 8.8E12 prints as w asterisks; a field too narrow
* keeps its leftmost w characters (RT63 STIFOK); an E exponent beyond 99 types ERR OEXP
* and prints its last two digits; A output/input carries 4 characters a word.
         IDENT CONV
         DEF   FOUT,EOUT,IOUT,RIN,IIN,AOUT,AIN
         REF   FW,FD,FSCALE,FLD,FLDN,FMTOUT,IOREAL
LDP      POPD  0125
STD      POPD  0107
XST      POPD  0104
LTF      POPD  0122
FLA      POPD  0131
FLS      POPD  0135
FLM      POPD  0141
FLD      POPD  0145
FLN      POPD  0147
*
* ---- FOUT: A:B in Fw.d -------------------------------------------------------------------
FOUT     DATA  0
         STD   FX
         CLA
         STA   FNEG
         STA   STRN
         STA   OUTN
         SKN   FX+1
         BRU   FO1
         LDA   =1
         STA   FNEG
         LDP   FX
         FLN
         STD   FX
* nP: the value times 10**n (fortran2.md 3.5), n as the FORMAT last set it
FO1      LDA   FSCALE
         SKE   =0
         BRU   FO1A
         BRU   FO1C
FO1A     SKN   FSCALE
         BRU   FO1B
         CNA
         BRM   POW10
         STD   FT
         LDP   FX
         FLD   FT
         STD   FX
         BRU   FO1C
FO1B     BRM   POW10
         FLM   FX
         STD   FX
FO1C     LDA   FD
         BRM   POW10
         FLM   FX
         FLA   HALF
         STD   FT
         LDA   FT
         ETR   =0777
         SKA   =0400
         BRU   FO2
         SKG   =43
         BRU   FO2
         LDA   FW
         STA   OUTN
FOSTAR   LDA   OUTN
         SKE   =0
         BRU   *+2
         BRR   FOUT
         SKR   OUTN
         LDA   =054
         BRM   FMTOUT
         BRU   FOSTAR
FO2      BRM   INTDIG
         LDA   FNEG
         SKE   =0
         LDA   =040
         SKE   =0
         BRM   POUT
* zeros in front so that there are at least d+1 digits
         LDA   FD
         ADD   =1
         SUB   STRN
         STA   FZ
         SKN   FZ
         BRU   *+2
         BRU   FO4
         SKE   =0
         BRM   PADSTR
* the digits, the point before the last d
FO4      LDA   STRN
         SUB   FD
         STA   FZ
         CLA
         STA   FI
FO5      LDA   FI
         SKE   STRN
         BRU   FO6
* F w.0 ends with its point
         LDA   FD
         SKE   =0
         BRU   FO5A
         LDA   =033
         BRM   POUT
FO5A     BRM   FIT
         BRR   FOUT
FO6      LDA   FI
         SKE   FZ
         BRU   FO7
         LDA   =033
         BRM   POUT
FO7      LDX   FI
         LDA   STR,2
         BRM   POUT
         MIN   FI
         BRU   FO5
*
* ---- EOUT: A:B in Ew.d: [-]0.ddddE[ -]nn ----------------------------------------------------
EOUT     DATA  0
         STD   FX
         CLA
         STA   FNEG
         STA   STRN
         STA   OUTN
         STA   EP
         SKN   FX+1
         BRU   EO1
         LDA   =1
         STA   FNEG
         LDP   FX
         FLN
         STD   FX
EO1      LDA   FX+1
         SKE   =0
         BRU   *+2
         BRU   EO5
* p = (exponent * 1233) >> 12, an estimate of the decimal exponent
         LDA   FX
         ETR   =0777
         SKA   =0400
         SUB   =01000
         STA   EP
         CLB
         LSH   10
         STA   FZ
         LDA   EP
         CLB
         LSH   7
         ADD   FZ
         STA   FZ
         LDA   EP
         CLB
         LSH   6
         ADD   FZ
         STA   FZ
         LDA   EP
         CLB
         LSH   4
         ADD   FZ
         ADD   EP
         RSH   12
         STA   EP
         SKN   EP
         BRU   EO2
         CNA
         BRM   POW10
         STD   FT
         LDP   FX
         FLM   FT
         BRU   EO3
EO2      BRM   POW10
         STD   FT
         LDP   FX
         FLD   FT
EO3      STD   FX
* a >= 1: a = a / 10, p + 1
         FLS   ONE
         SKN   =0
         STA   FT
         SKN   FT
         BRU   EO3A
         BRU   EO4
EO3A     LDP   FX
         FLD   TEN
         STD   FX
         MIN   EP
* a < 0.1: a = a * 10, p - 1
EO4      LDP   ONE
         FLD   TEN
         STD   FT
         LDP   FX
         FLS   FT
         SKN   =0
         STA   FT
         SKN   FT
         BRU   EO5
         LDP   FX
         FLM   TEN
         STD   FX
         LDA   EP
         SUB   =1
         STA   EP
EO5      LDA   FD
         BRM   POW10
         FLM   FX
         FLA   HALF
         STD   FT
         BRM   INTDIG
         LDA   STRN
         SKG   FD
         BRU   EO6
         SKR   STRN
         MIN   EP
EO6      LDA   FX+1
         SKE   =0
         BRU   *+2
         STA   EP
         LDA   FNEG
         SKE   =0
         LDA   =040
         SKE   =0
         BRM   POUT
         CLA
         BRM   POUT
         LDA   =033
         BRM   POUT
         LDA   FD
         SUB   STRN
         STA   FZ
EO7      SKN   FZ
         BRU   *+2
         BRU   EO8
         LDA   FZ
         SKE   =0
         BRU   *+2
         BRU   EO8
         SKR   FZ
         CLA
         BRM   POUT
         BRU   EO7
EO8      CLA
         STA   FI
EO9      LDA   FI
         SKE   STRN
         BRU   EO10
         BRU   EO11
EO10     LDX   FI
         LDA   STR,2
         BRM   POUT
         MIN   FI
         BRU   EO9
EO11     LDA   =025
         BRM   POUT
         LDA   =060
         SKN   EP
         BRU   EO12
         LDA   EP
         CNA
         STA   EP
         LDA   =040
EO12     BRM   POUT
         LDA   EP
         SKG   =99
         BRU   EO13
         BRM*  0265
         DATA  'OEXP'
EO14     LDA   EP
         SKG   =99
         BRU   EO13
         SUB   =100
         STA   EP
         BRU   EO14
EO13     CLA
         STA   STRN
         LDA   EP
         LDB   =2
         BRM   DIGITS
         LDA   STR
         BRM   POUT
         LDA   STR+1
         BRM   POUT
         BRM   FIT
         BRR   EOUT
*
* ---- IOUT: A = integer in Iw ------------------------------------------------------------------
IOUT     DATA  0
         STA   IV
         CLA
         STA   STRN
         STA   OUTN
         SKN   IV
         BRU   IO1
         LDA   =040
         BRM   POUT
IO1      LDA   IV
         LDB   =1
         BRM   DIGNEG
         CLA
         STA   FI
IO2      LDA   FI
         SKE   STRN
         BRU   IO3
         BRM   FIT
         BRR   IOUT
IO3      LDX   FI
         LDA   STR,2
         BRM   POUT
         MIN   FI
         BRU   IO2
*
* ---- AOUT: A = up to 4 characters (first in bits 0-5) in Aw --------------------------------
AOUT     DATA  0
         STA   IV
         CLA
         STA   OUTN
         LDA   =-4
         STA   FI
AO1      CLA
         LDB   IV
         LSH   6
         STB   IV
         BRM   POUT
         MIN   FI
         SKN   FI
         BRU   *+2
         BRU   AO1
         BRM   FIT
         BRR   AOUT
*
* PADSTR: A = k > 0 zeros in front of STR.
PADSTR   DATA  0
         STA   PK2
         LDA   STRN
         STA   PI
PS1      LDA   PI
         SKE   =0
         BRU   PS2
         BRU   PS3
PS2      SKR   PI
         LDX   PI
         LDA   STR,2
         STA   PTMP
         LDA   PI
         ADD   PK2
         CAX
         LDA   PTMP
         STA   STR,2
         BRU   PS1
PS3      LDA   PK2
         STA   PI
PS4      LDA   PI
         SKE   =0
         BRU   *+2
         BRU   PS5
         SKR   PI
         LDX   PI
         CLA
         STA   STR,2
         BRU   PS4
PS5      LDA   PK2
         ADD   STRN
         STA   STRN
         BRR   PADSTR
PK2      DATA  0
PI       DATA  0
PTMP     DATA  0
*
* ---- INTDIG: the digits of FLOOR(FT), 0 <= FT < 2**23 * 10**6, into STR --------------------
INTDIG   DATA  0
         BRM   MILLN
         LDP   FT
         FLD   MILL
         XST   HI
         LTF   HI
         FLM   MILL
         STD   FU
         LDP   FT
         FLS   FU
         XST   LO
         LDA   LO
         SKG   =999999
         BRU   ID1
         SUB   =1000000
         STA   LO
         MIN   HI
ID1      SKN   LO
         BRU   ID2
         CLA
         STA   LO
ID2      CLA
         STA   STRN
         LDA   HI
         SKG   =0
         BRU   ID3
         LDB   =1
         BRM   DIGITS
         LDA   LO
         LDB   =6
         BRM   DIGITS
         BRR   INTDIG
ID3      LDA   LO
         LDB   =1
         BRM   DIGITS
         BRR   INTDIG
*
* MILLN: MILL = 10**6 as POW10 forms it (once).
MILLN    DATA  0
         LDA   MILLOK
         SKE   =0
         BRR   MILLN
         LDA   =6
         BRM   POW10
         STD   MILL
         LDA   =1
         STA   MILLOK
         BRR   MILLN
*
* ---- POW10: A = n (0..127) -> A:B = 10**n: 1.0 times 10, 10**2, 10**4 ... over n's bits ----
POW10    DATA  0
         STA   PN
         LDA   =PTAB
         STA   PTP
         LDP   ONE
         STD   PR
         LDA   =-7
         STA   PK
PW1      LDA   PN
         ETR   =1
         SKE   =0
         BRU   PW2
         BRU   PW3
PW2      LDP   PR
         FLM*  PTP
         STD   PR
PW3      LDA   PN
         RSH   1
         STA   PN
         LDA   PTP
         ADD   =2
         STA   PTP
         MIN   PK
         SKN   PK
         BRU   PW4
         BRU   PW1
PW4      LDP   PR
         BRR   POW10
*
* ---- DIGITS: A = n >= 0, B = fewest digits -> its decimal digits appended to STR ---------------
* DIGNEG: A = any integer -> the digits of |A| (also for -8388608), B as DIGITS.
DIGNEG   DATA  0
         STB   DMIN
         STA   DN
         SKN   DN
         CNA
         STA   DN
         BRU   DG0
DIGITS   DATA  0
         STB   DMIN
         CNA
         STA   DN
         LDA   DIGITS
         STA   DIGNEG
* DN = -n (the negative side holds every magnitude)
DG0      CLA
         STA   DSTART
         LDA   =6
         STA   DK
DG1      LDX   DK
         CLA
         STA   DD
DG2      LDA   DN
         ADD   PTEN,2
         SKG   =0
         BRU   *+2
         BRU   DG3
         STA   DN
         MIN   DD
         BRU   DG2
DG3      LDA   DD
         SKE   =0
         BRU   DGE
         LDA   DSTART
         SKE   =0
         BRU   DGE
         LDA   DMIN
         SKG   DK
         BRU   DGN
DGE      LDA   =1
         STA   DSTART
         LDX   STRN
         LDA   DD
         STA   STR,2
         MIN   STRN
DGN      SKR   DK
         BRU   DG1
         BRR   DIGNEG
*
* POUT: A = a character of the number being built, kept in io.s's input-field buffer FLD
* (output never needs it); FIT: those characters right-justified in FW (the leftmost FW
* characters when there are more).
POUT     DATA  0
         LDX   OUTN
         STA   FLD,2
         MIN   OUTN
         BRR   POUT
FIT      DATA  0
         LDA   FW
         SUB   OUTN
         STA   FZ
FT1      SKN   FZ
         BRU   *+2
         BRU   FT2
         LDA   FZ
         SKE   =0
         BRU   *+2
         BRU   FT2
         SKR   FZ
         LDA   =060
         BRM   FMTOUT
         BRU   FT1
FT2      CLA
         STA   FI
FT3      LDA   FI
         SKE   OUTN
         BRU   *+2
         BRR   FIT
         SKE   FW
         BRU   *+2
         BRR   FIT
         LDX   FI
         LDA   FLD,2
         BRM   FMTOUT
         MIN   FI
         BRU   FT3
*
* ---- IIN: the field FLD(0..FLDN-1) as an integer: sign, digits, blanks ignored ---------------
IIN      DATA  0
         CLA
         STA   IV
         STA   FNEG
         STA   FI
         BRM   SKIPBL
         SKE   =040
         BRU   II1
         LDA   =1
         STA   FNEG
         MIN   FI
         BRU   II2
II1      SKE   =020
         BRU   II2
         MIN   FI
II2      LDA   FI
         SKE   FLDN
         BRU   II3
         LDA   FNEG
         SKE   =0
         BRU   II2N
         LDA   IV
         CNA
         STA   FZ
         SKN   FZ
         BRR   IIN
         BRU   IOVF
II2N     LDA   IV
         BRR   IIN
II3      LDX   FI
         LDA   FLD,2
         MIN   FI
         BRM   ISBL
         BRU   II2
         SKG   =011
         BRU   II4
         BRU   IBAD
* IV = IV * 10 - digit (kept negative: the range reaches -8388608)
II4      STA   ID
         LDA   IV
         SKG   =-838861
         BRU   IOVF
         ADD   IV
         STA   FZ
         ADD   FZ
         ADD   FZ
         ADD   FZ
         ADD   FZ
         SUB   ID
         STA   FZ
         SKN   FZ
         BRU   II4Z
         BRU   II4S
II4Z     LDA   FZ
         SKE   =0
         BRU   IOVF
II4S     LDA   FZ
         STA   IV
         BRU   II2
IOVF     BRM*  0265
         DATA  'INOV'
         CLA
         BRR   IIN
IBAD     BRM*  0265
         DATA  'ICHR'
         CLA
         BRR   IIN
*
* SKIPBL: FI past the blanks of FLD; A = the character there (or 052 at the end).
SKIPBL   DATA  0
SB1      LDA   FI
         SKE   FLDN
         BRU   SB2
         LDA   =052
         BRR   SKIPBL
SB2      LDX   FI
         LDA   FLD,2
         BRM   ISBL
         BRU   SB3
         BRR   SKIPBL
SB3      MIN   FI
         BRU   SB1
* ISBL: A a blank (012 or 060)? then return to the next word, else skip it.
ISBL     DATA  0
         SKE   =012
         BRU   *+2
         BRR   ISBL
         SKE   =060
         BRU   *+2
         BRR   ISBL
         MIN   ISBL
         BRR   ISBL
*
* ---- RIN: the field as a REAL (236SYS): sign, digits, point, exponent (E, or a sign) --------
* v = v*10 + FLOAT(digit) for up to 11 significant digits; then v*10**p or v/10**-p.
RIN      DATA  0
         CLA
         STA   FNEG
         STA   FI
         STA   RSIG
         STA   RSC
         STA   RPT
         STA   REX
         STA   RENEG
         STA   FX
         STA   FX+1
         BRM   SKIPBL
         SKE   =040
         BRU   RI1
         LDA   =1
         STA   FNEG
         MIN   FI
         BRU   RI2
RI1      SKE   =020
         BRU   RI2
         MIN   FI
RI2      LDA   FI
         SKE   FLDN
         BRU   RI3
         BRU   RSCALE
RI3      LDX   FI
         LDA   FLD,2
         BRM   ISBL
         BRU   RI3B
         STA   ID
         SKE   =033
         BRU   RI4
         LDA   RPT
         SKE   =0
         BRU   RBAD
         LDA   =1
         STA   RPT
RI3B     MIN   FI
         BRU   RI2
RI4      SKG   =011
         BRU   RI5
         BRU   REXP
RI5      LDA   RSIG
         SKG   =10
         BRU   RI6
         LDA   RPT
         SKE   =0
         BRU   RI3B
         MIN   RSC
         BRU   RI3B
RI6      LDA   RSIG
         SKE   =0
         BRU   RI7
         LDA   ID
         SKE   =0
         BRU   RI7
         BRU   RI8
RI7      MIN   RSIG
RI8      LTF   ID
         STD   FU
         LDP   FX
         FLM   TEN
         FLA   FU
         STD   FX
         LDA   RPT
         SKE   =0
         BRU   *+2
         BRU   RI3B
         LDA   RSC
         SUB   =1
         STA   RSC
         BRU   RI3B
* the exponent: E, then an optional sign, or a sign alone
REXP     LDA   ID
         SKE   =025
         BRU   RX2
         MIN   FI
         BRM   SKIPBL
         SKE   =052
         BRU   RX1
         BRU   RBAD
RX1      STA   ID
RX2      LDA   ID
         SKE   =040
         BRU   RX3
         LDA   =1
         STA   RENEG
         MIN   FI
         BRU   RX4
RX3      SKE   =020
         BRU   RX5
         MIN   FI
         BRU   RX4
RX5      LDA   ID
         SKG   =011
         BRU   RX4
         BRU   RBAD
RX4      CLA
         STA   RED
RX6      LDA   FI
         SKE   FLDN
         BRU   RX7
         LDA   RED
         SKE   =0
         BRU   RX9
         BRU   RBAD
RX7      LDX   FI
         LDA   FLD,2
         MIN   FI
         BRM   ISBL
         BRU   RX6
         SKG   =011
         BRU   RX8
         BRU   RBAD
RX8      STA   ID
         LDA   =1
         STA   RED
         LDA   REX
         ADD   REX
         STA   FZ
         ADD   FZ
         ADD   FZ
         ADD   FZ
         ADD   FZ
         ADD   ID
         STA   REX
         SKG   =999
         BRU   RX6
         LDA   =999
         STA   REX
         BRU   RX6
RX9      LDA   RENEG
         SKE   =0
         BRU   *+2
         BRU   RSCALE
         LDA   REX
         CNA
         STA   REX
* p = scale + exponent - implied decimals (no point)
RSCALE   LDA   RPT
         SKE   =0
         BRU   RS1
         LDA   RSC
         SUB   FD
         STA   RSC
RS1      LDA   RSC
         ADD   REX
         STA   EP
         LDA   FX+1
         SKE   =0
         BRU   *+2
         BRU   RSDONE
         LDA   EP
         SKE   =0
         BRU   *+2
         BRU   RSDONE
         SKN   EP
         BRU   RS2
         CNA
         SKG   =127
         BRU   RS3
         CLA
         STA   FX
         STA   FX+1
         BRU   RSDONE
RS3      BRM   POW10
         STD   FT
         LDP   FX
         FLD   FT
         STD   FX
         BRU   RSDONE
RS2      SKG   =127
         BRU   RS4
         LDA   =077777777
         STA   017
         LDA   =037777777
         STA   FX+1
         LDA   =077777377
         STA   FX
         BRU   RSDONE
RS4      BRM   POW10
         FLM   FX
         STD   FX
RSDONE   LDA   FNEG
         SKE   =0
         BRU   *+2
         BRU   RSRET
         LDP   FX
         FLN
         STD   FX
RSRET    LDP   FX
         BRR   RIN
RBAD     BRM*  0265
         DATA  'ICHR'
         CLA
         CLB
         BRR   RIN
*
* ---- AIN: up to 4 characters of the field, left-justified, 060 blanks after -------------------
AIN      DATA  0
         CLA
         STA   FI
         STA   IV
         LDA   =-4
         STA   FZ
AI1      LDA   FI
         SKG   FLDN
         BRU   *+2
         BRU   AI2
         SKE   FLDN
         BRU   AI3
AI2      LDA   =060
         BRU   AI4
AI3      LDX   FI
         LDA   FLD,2
         MIN   FI
AI4      STA   ID
         LDA   IV
         CLB
         LSH   6
         ADD   ID
         STA   IV
         MIN   FZ
         SKN   FZ
         BRU   *+2
         BRU   AI1
         LDA   IV
         BRR   AIN
*
ONE      DATA  000000001,020000000
HALF     DATA  000000000,020000000
TEN      DATA  000000004,024000000
PTAB     DATA  000000004,024000000
         DATA  000000007,031000000
         DATA  000000016,023420000
         DATA  000000033,027657020
         DATA  067701066,021606744
         DATA  065012153,023561326
         DATA  051177325,030236017
PTEN     DATA  1,10,100,1000,10000,100000,1000000
MILL     BSS   2
MILLOK   DATA  0
FX       BSS   2
FT       BSS   2
FU       BSS   2
PR       BSS   2
PN       DATA  0
PTP      DATA  0
PK       DATA  0
HI       DATA  0
LO       DATA  0
FNEG     DATA  0
FZ       DATA  0
FI       DATA  0
EP       DATA  0
IV       DATA  0
ID       DATA  0
DN       DATA  0
DD       DATA  0
DK       DATA  0
DMIN     DATA  0
DSTART   DATA  0
RSIG     DATA  0
RSC      DATA  0
RPT      DATA  0
REX      DATA  0
RED      DATA  0
RENEG    DATA  0
STRN     DATA  0
STR      BSS   64
OUTN     DATA  0
         END
