* DMATH1 / FMATH1 -- the piston acceleration of the memo's eq. (4.6), in
* SYMBOL.
*
* Worked example (the inner-dead-point start of memo App. E, first step):
*     CALL DMATH1(PD,AD,PB,AB,PC,AC,PNB,FRICT,Y(2),WK)   once, in the main
*     ACCEL=FMATH1(PD)                                   every call of ACCEL
* with PD=150, AD=9.621, PB=60, AB=7.4315, PC=14.12, AC=63.455,
* PNB=PATM-1=13.7, FRICT=200, Y(2)=0 and WK=386.4/23.57 returns in A:B
*     WK*(PD*AD-PB*AB-PC*AC+PNB*(AC-AD)-SIGN(FRICT,Y(2)))
*        = 16.3937*638.801 = 10472.3,
* the acceleration typed in both P/ lines of the transcript.
*
* DMATH1 keeps only the ten argument addresses (memo App. B: "initializes
* SYMBOL subroutine to calculate acceleration"); it is called before the
* parameters are read, so no value can be taken at that time. FMATH1 takes PD
* as its own argument (ACCEL passes C(3)) and the nine others through the
* saved addresses. Calling convention of compiled FORTRAN (fortran2.md 5.3,
* fortran/runtime_abi.h): entry word = return link (BRM), BRM* 0201 prologue,
* one FSD per REAL dummy, BRM* 0202 argument-count check, value in A:B, BRR
* entry. Friction: SIGN(FRICT,Y(2)) semantics -- subtracted when Y(2) >= 0
* (zero is all zero bits in the 39-bit format, so only a set sign bit counts
* as negative); the transcript's first P/ line needs this (listings/NOTES.md
* A2). Evaluation order is FORTRAN's left-to-right:
*     ((((PD*AD-PB*AB)-PC*AC)+PNB*(AC-AD))-F)*WK,
* all with the run-time's truncating POPs,
* so the result is what the FORTRAN statement would give.
*
* Known inaccuracies: the memo's map gives DMATH1 225 words; this unit is 75
* (with its literals), because the lab's own (faster) arithmetic is not known
* and the run-time's POPs are used instead -- FMATH1 is therefore as slow as
* the FORTRAN statement, not faster. A fixed-point FMATH1 would change typed
* digits: its value is typed (Z(2), P/ lines) and feeds every integrated one
* (listings/NOTES.md P9). FRICT is taken as given (SIGN would use
* ABS(FRICT)); the memo's FRICT = 200 is positive.
*
         IDENT DMATH1
         DEF   DMATH1,FMATH1
FSD      POPD  0101
LDP      POPD  0125
STD      POPD  0107
FLA      POPD  0131
FLS      POPD  0135
FLM      POPD  0141
*
* DMATH1(PD,AD,PB,AB,PC,AC,PNB,FRICT,Y(2),WK): save the ten actual addresses.
DMATH1   DATA  0                 return link
         BRM*  0201              argument read pointer 016 <- 071
         FSD   SPD
         FSD   SAD
         FSD   SPB
         FSD   SAB
         FSD   SPC
         FSD   SAC
         FSD   SPNB
         FSD   SFR
         FSD   SY2
         FSD   SWK
         BRM*  0202              ERR ARGN unless exactly ten were passed
         LDA   SY2               Y(2)'s low word has the exponent,
         ETR   =037777           the word after it the sign (fortran2.md 4.2)
         ADD   =1
         STA   SY2H
         BRR   DMATH1
*
* FMATH1(PD): eq. (4.6).
FMATH1   DATA  0                 return link
         BRM*  0201
         FSD   SPDF
         BRM*  0202
         LDP*  SPB               PB*AB
         FLM*  SAB
         STD   PBAB
         LDP*  SPC               PC*AC
         FLM*  SAC
         STD   PCAC
         LDP*  SAC               PNB*(AC-AD)
         FLS*  SAD
         FLM*  SPNB
         STD   PNBT
         LDP*  SPDF              PD*AD-PB*AB-PC*AC+PNB*(AC-AD)
         FLM*  SAD
         FLS   PBAB
         FLS   PCAC
         FLA   PNBT
         SKN*  SY2H              Y(2) < 0: friction points forward
         BRU   FWD
         FLA*  SFR
         BRU   TIMESWK
FWD      FLS*  SFR               Y(2) >= 0: friction opposes the motion
TIMESWK  FLM*  SWK               times g/W
         BRR   FMATH1
*
* Dummy-argument slots (2 words each: the address, and the address with the
* index tag).
SPD      BSS   2
SAD      BSS   2
SPB      BSS   2
SAB      BSS   2
SPC      BSS   2
SAC      BSS   2
SPNB     BSS   2
SFR      BSS   2
SY2      BSS   2
SWK      BSS   2
SPDF     BSS   2
SY2H     DATA  0                 address of the high (sign) word of Y(2)
PBAB     BSS   2                 products kept between POPs
PCAC     BSS   2
PNBT     BSS   2
         END
