* stmt.s -- the run-time's statement routines and low memory (fortran2.md 3.7, 4.3, 5.3-5.5)
*
* Worked example:  SENSE LIGHT 3 / IF (SENSE LIGHT 3) 20,30  compiles to
*        LDA =3; BRM* 0227          light 3 on:  cell 075 |= 4
*        LDA =3; BRM* 0205; BRU 20; BRU 30
* 205SYS finds bit 4 set, clears it and returns to the first BRU (statement 20).
*
* Contents: low-memory cells (1 = BRU SYSINI, 015/016 argument pointers, 023-027 and
* 076/077 constants, 071/072 argument table, 075 sense lights), the transfer-vector
* slots 0201-0206, 0227 and the POP vector words of XSD FSD DOX DOF AGX AGF XFA FFA XNA
* FNA ALX ALF; SYSINI, STOP (203SYS), IF SENSE SWITCH (204SYS), IF SENSE LIGHT (205SYS),
* SENSE LIGHT (227SYS), computed GO TO (206SYS), prologue 201SYS and argument check
* 202SYS, and the message typer at 0401 (BRM 0401 or BRM* 0265 + a 4-character word).
*
* Magnetic tape (REWIND 0215, READ TAPE 0217, READ INPUT TAPE 0220, WRITE TAPE 0221,
* WRITE OUTPUT TAPE 0222, BACKSPACE 0225, END FILE 0226) types ERR MTAP and stops: the
* emulated 920 has no tape units.
*
* Known inaccuracies: the 1965 routines are known only by their sizes and messages, so
* every sequence here is a reconstruction; SYSINI restarts the main program through the
* cell MAINGO, which the loader (or the test) must set -- 0 means "no restart, halt";
* an out-of-range computed GO TO index types ERR CGTO and halts (RT63's continuation
* after the message is not known). DOF uses fp.s's LDP FLA FLS STD (the only POPs this
* file calls).
         IDENT STMT
LDP      POPD  0125
STD      POPD  0107
FLA      POPD  0131
FLS      POPD  0135
         DEF   SYSINI,MAINGO,STOP,ERRTYP,ERRSLT,TYPMSG,TYPBUF,MSGBUF,MSGN
*
*
* ---- SYSINI: location 1 --------------------------------------------------------------------
* Clears the sense lights and the argument pointers, types LOADING COMPLETE, halts; RUN
* starts the main program at MAINGO (0: halt again).
SYSINI   CLA
         STA   075
         LDA   071
         STA   015
         STA   016
         LDX   =-16
SYSI1    LDA   LCTEXT+16,2
         STA   MSGBUF+16,2
         BRX   SYSI1
         LDA   =16
         STA   MSGN
         BRM   TYPMSG
SYSH     HLT
         LDA   MAINGO
         SKE   =0
         BRU*  MAINGO
         BRU   SYSH
MAINGO   DATA  0
LCTEXT   DATA  043,046,021,024,031,045,027,060,023,046,044,047,043,025,063,025
*
* ---- 203SYS: STOP and END ----------------------------------------------------------------
* Types CR *STOP* CR and halts; RUN goes to location 1 (3.7).
STOP     DATA  0
         CLA
         STA   MSGN
         BRM   TYPMSG
         LDX   =-6
STOP1    LDA   STTEXT+6,2
         STA   MSGBUF+6,2
         BRX   STOP1
         LDA   =6
         STA   MSGN
         BRM   TYPMSG
         HLT
         BRU   1
STTEXT   DATA  054,062,063,046,047,054
*
* ---- TYPMSG: type MSGBUF(0..MSGN-1) and a CR on the typewriter --------------------------------
TYPMSG   DATA  0
         LDA   =MSGBUF
         LDB   MSGN
         BRM   TYPBUF
         BRR   TYPMSG
*
* TYPBUF: A = address of a buffer of characters (one a word, right-justified), B = their
* count. Types them and a CR on the typewriter (unit 041, one character a word), 060
* blanks as the typewriter's 012 (fortran2.md 6), and waits until W is free again.
TYPBUF   DATA  0
         STA   TBP
         STB   TBN
         EOM   02041
TB1      LDA   TBN
         SKE   =0
         BRU   TB2
         LDA   =052
         BRM   TBCH
         TOPW
TB3      BRTW
         BRU   TB3
         BRR   TYPBUF
TB2      LDA*  TBP
         MIN   TBP
         SKR   TBN
         ETR   =077
         SKE   =060
         BRU   *+2
         LDA   =012
         BRM   TBCH
         BRU   TB1
* (a cyclic shift: LSH would pass a character's bit 040 through the sign and set OV)
TBCH     DATA  0
         CLB
         LCY   18
         STA   TBW
         MIW   TBW
         BRR   TBCH
TBP      DATA  0
TBN      DATA  0
TBW      DATA  0
MSGN     DATA  0
MSGBUF   BSS   20
*
* ---- 0401: the message typer, BRM 0401 / DATA 'CODE' or BRM* 0265 / DATA 'CODE' ------------
* As in the 1963 run-time (fortran2.md 3.7: "type ERR and a 4-letter code, then continue
* (some halt)"), the form of the call decides:
*  BRM 0401 (the library functions' errors: SQRT, LOG, EXP, 0**N, N**F) types
*    ERR CODE and three blanks, CR, and returns past the code word with A, B and X kept;
*  BRM* 0265 (0265 holds 0401; the run-time's own errors) types CR ERR CODE nnnSYS CR
*    (nnn = ERRSLT, the slot of the statement routine running, 0 = none) and halts; RUN
*    continues after the code word.
ERRTYP   STA   ERSA
         STB   ERSB
         STX   ERSX
         LDA   0401
         ETR   =037777
         STA   ERRA
         LDA*  ERRA
         STA   ERRI
         MIN   ERRA
         LDA*  ERRA
         STA   ERRW
         LDA   ERRI
         SKA   =040000
         BRU   ERRH
         LDA   =11
         STA   MSGN
         LDA   =060
         STA   MSGBUF+8
         STA   MSGBUF+9
         STA   MSGBUF+10
         BRM   ERRTXT
         BRM   TYPMSG
         LDA   ERSA
         LDB   ERSB
         LDX   ERSX
         MIN   0401
         BRR   0401
ERRH     CLA
         STA   MSGN
         BRM   TYPMSG
         LDA   =8
         STA   MSGN
         BRM   ERRTXT
         LDA   ERRSLT
         SKE   =0
         BRU   ERRT2
         BRU   ERRT3
ERRT2    LDA   =060
         STA   MSGBUF+8
         LDX   =-3
         LDB   ERRSLT
         LSH   15
ERRT4    CLA
         LSH   3
         STA   MSGBUF+12,2
         BRX   ERRT4
         LDA   =062
         STA   MSGBUF+12
         LDA   =070
         STA   MSGBUF+13
         LDA   =062
         STA   MSGBUF+14
         LDA   =15
         STA   MSGN
ERRT3    BRM   TYPMSG
         HLT
         LDA   ERSA
         LDB   ERSB
         LDX   ERSX
         MIN   0401
         BRR   0401
* ERRTXT: MSGBUF(0..7) = E R R blank and the four characters of ERRW
ERRTXT   DATA  0
         LDA   =025
         STA   MSGBUF
         LDA   =051
         STA   MSGBUF+1
         STA   MSGBUF+2
         LDA   =060
         STA   MSGBUF+3
         LDX   =-4
ERRT1    CLA
         LDB   ERRW
         LSH   6
         STB   ERRW
         STA   MSGBUF+8,2
         BRX   ERRT1
         BRR   ERRTXT
ERSA     DATA  0
ERSB     DATA  0
ERSX     DATA  0
ERRI     DATA  0
ERRA     DATA  0
ERRW     DATA  0
ERRSLT   DATA  0
*
* ---- 227SYS: SENSE LIGHT n (A = n); 0 turns all off; n outside 0..24: ERR SNLT --------------
SLIGHT   DATA  0
         STA   SLN
         SKE   =0
         BRU   SLT1
         STA   075
         BRR   SLIGHT
SLT1     LDA   SLN
         BRM   LBIT
         DATA  'SNLT'
         MRG   075
         STA   075
         BRR   SLIGHT
SLN      DATA  0
*
* LBIT: A = n -> A = 2**(n-1) (0 for n = 0); n outside 0..24 types ERR (code in the word
* after the BRM) and returns with A = 0. Returns past the code word.
LBIT     DATA  0
         STA   LBN
         SKN   LBN
         BRU   LB1
         BRU   LBBAD
LB1      SKG   =24
         BRU   LB2
LBBAD    LDA   LBIT
         ETR   =037777
         ADD   =1
         STA   LBA
         LDA*  LBA
         STA   LBCODE
         BRM*  0265
LBCODE   DATA  0
         CLA
         BRU   LBRET
LB2      SKE   =0
         BRU   LB3
         BRU   LBRET
LB3      LDA   =1
         STA   LBV
         LDX   LBN
LB4      EAX   -1,2
         CXA
         ETR   =037777
         SKE   =0
         BRU   LB5
         LDA   LBV
         BRU   LBRET
LB5      LDA   LBV
         ADD   LBV
         STA   LBV
         BRU   LB4
LBRET    MIN   LBIT
         BRR   LBIT
LBN      DATA  0
LBA      DATA  0
LBV      DATA  0
*
* ---- 205SYS: IF (SENSE LIGHT n) n1,n2 -- tests and turns the light off (3.7) ---------------
IFSLT    DATA  0
         SKE   =0
         BRU   ISL0
         BRM*  0265
         DATA  'IFSL'
         BRU   ISLOFF
ISL0     BRM   LBIT
         DATA  'IFSL'
         STA   ISLB
         ETR   075
         SKE   =0
         BRU   ISL1
ISLOFF   MIN   IFSLT
         BRR   IFSLT
ISL1     LDA   ISLB
         EOR   =077777777
         ETR   075
         STA   075
         BRR   IFSLT
ISLB     DATA  0
*
* ---- 204SYS: IF (SENSE SWITCH n) n1,n2 -- breakpoint switch n, SKS 020400>>(n-1) (3.7) -----
IFSSW    DATA  0
         SKE   =1
         BRU   ISS2
         BPT1
         BRU   ISSON
         BRU   ISSOFF
ISS2     SKE   =2
         BRU   ISS3
         BPT2
         BRU   ISSON
         BRU   ISSOFF
ISS3     SKE   =3
         BRU   ISS4
         BPT3
         BRU   ISSON
         BRU   ISSOFF
ISS4     SKE   =4
         BRU   ISSBAD
         BPT4
         BRU   ISSON
         BRU   ISSOFF
ISSBAD   BRM*  0265
         DATA  'IFSS'
ISSOFF   MIN   IFSSW
ISSON    BRR   IFSSW
*
* ---- 206SYS: GO TO (l1,...,lk),I -- A = I; the next word is k, then k BRU words ------------
CGOTO    DATA  0
         STA   CGI
         LDA   CGOTO
         ETR   =037777
         ADD   =1
         STA   CGA
         LDA*  CGA
         STA   CGK
         LDA   CGI
         SKG   =0
         BRU   CGBAD
         SKG   CGK
         BRU   CGOK
CGBAD    BRM*  0265
         DATA  'CGTO'
         LDA   CGK
CGOK     ADD   CGA
         STA   CGA
         BRU*  CGA
CGI      DATA  0
CGA      DATA  0
CGK      DATA  0
*
* ---- magnetic tape (0215 0217-0222 0225 0226): this 920 has none (the memo's had none)
* READ/WRITE (INPUT/OUTPUT) TAPE, REWIND, BACKSPACE, END FILE type ERR MTAP nnnSYS and
* stop for good: the list that follows cannot be served.
MT215    DATA  0
         LDA   =0215
         BRU   NOMT
MT217    DATA  0
         LDA   =0217
         BRU   NOMT
MT220    DATA  0
         LDA   =0220
         BRU   NOMT
MT221    DATA  0
         LDA   =0221
         BRU   NOMT
MT222    DATA  0
         LDA   =0222
         BRU   NOMT
MT225    DATA  0
         LDA   =0225
         BRU   NOMT
MT226    DATA  0
         LDA   =0226
         BRU   NOMT
NOMT     STA   ERRSLT
         BRM*  0265
         DATA  'MTAP'
NOMT1    HLT
         BRU   NOMT1
*
* ---- argument passing (5.3): XFA/FFA first actual, XNA/FNA next; the callee's 201SYS,
* XSD/FSD dummies and 202SYS. A table word = address (+ 01000000, the word at 0254, when
* REAL). The caller's POPs as the 1963 run-time's (same words, same 920 time): XFA/FFA
* start the table at 071 and a count of its size (072) less one in APCNT; every actual
* counts one more, and once the count goes below 0 the actual is stored all the same and
* ERR SIZE typed (halting form). A REAL's index is doubled (2-word elements) before EAX*.
XFAP     CLA
         STX   APX
XFA1     LDB   071
         STB   015
         LDB   072
         STB   APCNT
         SKR   APCNT
         BRU   APPUT
         BRM*  0265
         DATA  'SIZE'
         BRU   APPUT
FFAP     BRM   APDBL
         LDA   0254
         BRU   XFA1
FNAP     BRM   APDBL
         LDA   0254
         BRU   APPUT
XNAP     CLA
         STX   APX
APPUT    STA*  015
         EAX*  0
         CXA
         ETR   =037777
         ADM*  015
         MIN   015
         LDX   APX
         SKR   APCNT
         BRR   0
         BRM*  0265
         DATA  'SIZE'
         BRR   0
* APDBL: X doubled (the caller's kept in APX), A and B kept
APDBL    DATA  0
         STX   APX
         STA   APA
         RCH   061
         LCY   1
         XXB
         LDA   APA
         BRR   APDBL
APX      DATA  0
APA      DATA  0
APCNT    DATA  0
*
PROLOG   DATA  0
         LDA   071
         STA   016
         BRR   PROLOG
*
* XSD/FSD (POP words 0100/0101), the callee's dummy: the actual's table word at (016)
* fills the dummy's two-word slot at the operand address, slot = the table word as it is
* (its address and REAL flag), slot+1 = the same with the index tag (the word at 077), and
* 016 steps on. SKM compares only the flag bit (B = 01000000): A holds the flag the dummy
* wants (0 for XSD), so the MRG that follows leaves the table word in A either way. A flag
* of the wrong type: ERR ARGM (halting form), and RUN stores the slot all the same. No
* check that an actual is left (the table word at 016 is taken as it is). Leaves X as it
* was, A = slot+1, B = 01000000: as the 1963 run-time's FSD/XSD, in the same time.
XSDP     CLA
         BRU   SDGET
FSDP     LDA   0254
SDGET    LDB   0254
         STX   SDX
         EAX*  0
         SKM*  016
         BRU   SDBAD
SDPUT    MRG*  016
         MIN   016
         STA   0,2
         MRG   077
         STA   1,2
         LDX   SDX
         BRR   0
* A wrong type: ERR ARGM typed (the message typer's going-on form), then the halt at
* 0415 (ARGHLT), where the 1963 run-time's typer halts for it; RUN goes on. The typer's
* own POPs overwrite location 0: the mark is kept in SDMARK meanwhile.
SDBAD    STA   SDA
         LDA   0
         STA   SDMARK
         BRM   0401
         DATA  'ARGM'
         BRM   ARGHLT
         LDA   SDMARK
         STA   0
         LDA   SDA
         BRU   SDPUT
SDX      DATA  0
SDA      DATA  0
SDMARK   DATA  0
*
* 202SYS: every actual consumed (016 = 015), else ERR ARGN, typed in the going-on form
* (BRM 0401), and the program continues. The write pointer 015 is left where the call's
* last actual put it: the next call's XFA/FFA restarts it at 071 (a CALL with no
* arguments writes no table word and so does not).
ARGCHK   DATA  0
         LDA   016
         SKE   015
         BRU   ACBAD
         BRR   ARGCHK
ACBAD    BRM   0401
         DATA  'ARGN'
         BRR   ARGCHK
*
* ---- DO with a non-unit step (5.4): A = step, operand = limit, next word = address of the
* index. i += step; continue (return past the next two words, into the body) while i <= limit
* for a positive step (i >= limit for a negative one), else return to the BRU exit word.
DOXP     STA   DOSTEP
         LDA   0
         STA   DOMARK
         LDA*  0
         STA   DOLIM
         LDA   DOMARK
         ETR   =037777
         ADD   =1
         STA   DOA
         LDA*  DOA
         STA   DOA
         LDA*  DOA
         ADD   DOSTEP
         STA*  DOA
         SKN   DOSTEP
         BRU   DOPOS
         LDA   DOLIM
         SKG*  DOA
         BRU   DOBODY
         BRU   DOEXIT
DOPOS    SKG   DOLIM
         BRU   DOBODY
DOEXIT   MIN   DOMARK
         BRR   DOMARK
DOBODY   MIN   DOMARK
         MIN   DOMARK
         BRR   DOMARK
DOSTEP   DATA  0
DOLIM    DATA  0
DOMARK   DATA  0
DOA      DATA  0
*
* DOF: the same with REAL index, step (A:B) and limit, through the floating POPs.
DOFP     STB   DFSTEP
         STA   DFSTEP+1
         LDA   0
         STA   DOMARK
         STX   DFX
         LDA   DFX
         ADD   DFX
         CAX
         EAX*  0
         STX   DFLIM
         LDX   DFX
         LDA   DFLIM
         ETR   =037777
         STA   DFLIM
         LDA   DOMARK
         ETR   =037777
         ADD   =1
         STA   DOA
         LDA*  DOA
         ETR   =037777
         STA   DOA
         LDP*  DOA
         FLA   DFSTEP
         STD*  DOA
         FLS*  DFLIM
         STA   DFD
         SKN   DFSTEP+1
         BRU   DFPOS
* negative step: go on while index - limit >= 0
         SKN   DFD
         BRU   DOBODY
         BRU   DOEXIT
* positive step: go on while index - limit <= 0
DFPOS    SKN   DFD
         BRU   *+2
         BRU   DOBODY
         LDA   DFD
         SKE   =0
         BRU   DOEXIT
         BRU   DOBODY
DFSTEP   BSS   2
DFLIM    DATA  0
DFX      DATA  0
DFD      DATA  0
*
* ---- ASSIGN / assigned GO TO (5.4): ALX M; BRU label stores the label; AGX M jumps there.
ALXP     LDA   0
         STA   ALMARK
         ETR   =037777
         ADD   =1
         STA   ALA
         LDA*  ALA
         ETR   =037777
         STA*  0
         MIN   ALMARK
         BRR   ALMARK
ALFP     LDA   0
         STA   ALMARK
         STX   ALX2
         LDA   ALX2
         ADD   ALX2
         CAX
         EAX*  0
         STX   ALA2
         LDX   ALX2
         LDA   ALMARK
         ETR   =037777
         ADD   =1
         STA   ALA
         LDA*  ALA
         ETR   =037777
         STA   ALV
         LDA   ALA2
         ETR   =037777
         ADD   =1
         STA   ALA2
         LDA   ALV
         STA*  ALA2
         MIN   ALMARK
         BRR   ALMARK
ALMARK   DATA  0
ALA      DATA  0
ALA2     DATA  0
ALX2     DATA  0
ALV      DATA  0
AGXP     LDA*  0
         BRU   AGGO
AGFP     STX   ALX2
         LDA   ALX2
         ADD   ALX2
         CAX
         EAX*  0
         STX   ALA2
         LDX   ALX2
         LDA   ALA2
         ETR   =037777
         ADD   =1
         STA   ALA2
         LDA*  ALA2
AGGO     ETR   =037777
         SKE   =0
         BRU   AGOK
         BRM*  0265
         DATA  'LABL'
         HLT
AGOK     STA   ALA
         BRU*  ALA
*
RELEND   EQU   *
* ---- low memory ------------------------------------------------------------------------
         AORG  1
         BRU   SYSINI       restart point: STOP's RUN comes here (3.7)
         AORG  015
         DATA  ARGTAB       argument table write pointer
         DATA  ARGTAB       argument table read pointer
         AORG  023
         DATA  0,1,040000000,077777777,037777
         AORG  071
         DATA  ARGTAB,21    argument table base and size (5.3): 20 actuals, the 21st ERR SIZE
* 073, 074: the table base with the index tag, and as an indirect address (EAX* 074 is the
* first actual's address): the 1965 library reaches its arguments so (fortran2.md 5.3)
         DATA  020000000+ARGTAB,040000+ARGTAB
         AORG  075
         DATA  0            sense lights, light n = bit 2**(n-1)
         DATA  1,020000000
*
* ---- transfer-vector and POP-vector words ------------------------------------------------
         AORG  0201
         BRU   PROLOG
         BRU   ARGCHK
         BRU   STOP
         BRU   IFSSW
         BRU   IFSLT
         BRU   CGOTO
         AORG  0215
         BRU   MT215
         AORG  0217
         BRU   MT217
         BRU   MT220
         BRU   MT221
         BRU   MT222
         AORG  0225
         BRU   MT225
         BRU   MT226
         BRU   SLIGHT
         AORG  0100
         BRU   XSDP
         BRU   FSDP
         AORG  0110
         BRU   DOXP
         BRU   DOFP
         AORG  0112
         BRU   AGXP
         BRU   AGFP
         BRU   XFAP
         BRU   FFAP
         BRU   XNAP
         BRU   FNAP
         AORG  0150
         BRU   ALXP
         BRU   ALFP
*
* 0254: the REAL flag of an argument table word, as the library tests it (SKA 0254);
* 0265: the message typer's address, for the halting form BRM* 0265
         AORG  0254
         DATA  01000000
         AORG  0265
         DATA  0401
* the argument table: absolute, so that 073/074 can hold it with their flags
         AORG  0300
ARGTAB   BSS   22
* the message typer: BRM 0401 stores the link at 0401 and runs 0402
         AORG  0401
         DATA  0
         BRU   ERRTYP
* ARGHLT: the halt of a wrong-type dummy (XSD/FSD), P = 0416 at the halt
         AORG  0414
ARGHLT   DATA  0
         HLT
         BRR   ARGHLT
* back to the relocatable section, so that the literal pool follows the code
         ORG   RELEND
         END
