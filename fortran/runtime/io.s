* io.s -- the run-time's I/O statements, list items and record drivers (fortran2.md 3.5, 3.6)
*
* Worked example:  TYPE 100,I,X   with  100 FORMAT ($I=$I3,F12.6)   compiles to
*        BRM* 0214 / DATA L100 / XIO I / FIO X / BRM* 0223
* 214SYS (TYPE) starts the FORMAT and an empty record; XIO asks the scanner for the next
* field (I3) and converts I into the record; FIO does the same with F12.6; 223SYS emits
* the text up to the next field or the end, and types the record and a CR:
*        I=  3   60.000000
*
* Statements (slot, device, connect): TYPE 0214 typewriter EOM 02041; ACCEPT 0207 keyboard
* EOM 02001; ACCEPT TAPE 0210 paper-tape reader EOM 02004; PUNCH TAPE 0213 punch EOM 02044;
* READ 0216 card reader EOM 02006; PUNCH 0212 card punch EOM 02046; PRINT 0211 line
* printer EOM 02060. One character a word on all of them. Records: output ends with CR
* (052) on the typewriter and the tape punch (fortran2.md 11 #5; the punch's first
* record of a run gets 12 blank leader frames); the printer takes
* column 1 as carriage control (blank = next line, 0 = skip a line, 1 = new page, any
* other character, + included, as blank); a card
* is 80 columns (060 blanks). Input: the keyboard and the tape reader read up to the CR,
* a card 80 columns; in a field a comma ends the field early, the end of the record ends
* it and every later item reads as 0 (fortran2.md 3.5, 11 #4).
*
* Known inaccuracies: the record buffer holds 132 characters, one a word (RT63 packs 33
* words); the printer is spaced after a line is printed, the '0' and '1' controls before
* it; PUNCH sends its 80 columns once per card row (12 times), as the emulated punch
* takes a card; an I field given a REAL item (or F/E an INTEGER) converts the value
* instead of printing garbage.
         IDENT IO
         DEF   IODIR,FMTOUT,FMTSKP,FMTIN,RECSEP,BUF,BUFN,INPOS,IOREAL,FLD,FLDN
         REF   FMTBEG,FMTNXT,FMTRES,FBASE,FW,FD,FANY,ERRSLT,TYPBUF
         REF   FOUT,EOUT,IOUT,RIN,IIN,AOUT,AIN
LDP      POPD  0125
STD      POPD  0107
XST      POPD  0104
LTF      POPD  0122
*
* ---- statement entries: BRM* 0nnn stores the link in the entry word ---------------------
TYPE     DATA  0
         LDA   =0214
         LDB   TYPE
         LDX   =0
         BRU   IOGO
ACCEPT   DATA  0
         LDA   =0207
         LDB   ACCEPT
         LDX   =1
         BRU   IOGO
ACCTAP   DATA  0
         LDA   =0210
         LDB   ACCTAP
         LDX   =2
         BRU   IOGO
PUNTAP   DATA  0
         LDA   =0213
         LDB   PUNTAP
         LDX   =3
         BRU   IOGO
READ     DATA  0
         LDA   =0216
         LDB   READ
         LDX   =4
         BRU   IOGO
PUNCH    DATA  0
         LDA   =0212
         LDB   PUNCH
         LDX   =5
         BRU   IOGO
PRINT    DATA  0
         LDA   =0211
         LDB   PRINT
         LDX   =6
         BRU   IOGO
*
* IOGO: A = slot, B = link (address of the BRM*), X = device 0-6. The word after the BRM*
* is the FORMAT's address (its BRU word); returns to the first list item.
IOGO     STA   ERRSLT
         STB   IOLINK
         STX   IODEV
* input from the keyboard (1), the tape reader (2) and the card reader (4)
         CLA
         STA   IODIR
         LDA   IODEV
         SKE   =1
         BRU   *+2
         BRU   IOG0
         SKE   =2
         BRU   *+2
         BRU   IOG0
         SKE   =4
         BRU   IOG1
IOG0     LDA   =1
         STA   IODIR
IOG1     LDA   IOLINK
         ETR   =037777
         ADD   =1
         STA   IOT
         LDA*  IOT
         ETR   =037777
         ADD   =1
         STA   FBASE
         BRM   FMTBEG
         CLA
         STA   BUFN
         STA   INPOS
         STA   IOEOR
         LDA   IODIR
         SKE   =0
         BRM   RECIN
         MIN   IOLINK
         BRR   IOLINK
*
* ---- XIO / FIO (POPs 0120 / 0121): one list item; FIO doubles X (2-word elements) ------
XIOP     LDA   0
         STA   IOMARK
         STX   IOSAVX
         EAX*  0
         CLA
         BRU   IOITEM
FIOP     LDA   0
         STA   IOMARK
         STX   IOSAVX
         LDA   IOSAVX
         ADD   IOSAVX
         CAX
         EAX*  0
         LDA   =1
IOITEM   STA   IOREAL
         STX   IOEA
         LDA   IOEA
         ETR   =037777
         STA   IOEA
         BRM   ITEM
         LDX   IOSAVX
         BRR   IOMARK
*
* ITEM: IOEA = the item's address, IOREAL = 1 for REAL. One field of the FORMAT.
ITEM     DATA  0
         BRM   FMTNXT
         SKE   =0
         BRU   IT1
         BRM   RECSEP
         BRM   FMTRES
         BRM   FMTNXT
         SKE   =0
         BRU   IT1
         BRM*  0265
         DATA  'EIOL'
         HLT
         BRR   ITEM
IT1      STA   ICODE
         LDA   IODIR
         SKE   =0
         BRU   ITIN
* output: the value to VAL (A:B for REAL), then the conversion by the field's code
         LDA   ICODE
         SKE   =021
         BRU   IT2
         LDA*  IOEA
         BRM   AOUT
         BRR   ITEM
IT2      SKE   =031
         BRU   IT3
         LDA   IOREAL
         SKE   =0
         BRU   IT2R
         LDA*  IOEA
         BRU   IT2I
IT2R     LDP*  IOEA
         XST   ITMP
         LDA   ITMP
IT2I     BRM   IOUT
         BRR   ITEM
IT3      LDA   IOREAL
         SKE   =0
         BRU   IT3R
         LTF*  IOEA
         BRU   IT3F
IT3R     LDP*  IOEA
IT3F     STD   VAL
         LDA   ICODE
         SKE   =025
         BRU   IT3G
         LDP   VAL
         BRM   EOUT
         BRR   ITEM
IT3G     LDP   VAL
         BRM   FOUT
         BRR   ITEM
* input: the field's characters to FLD (a comma or the end of the record ends it)
ITIN     BRM   GETFLD
         LDA   ICODE
         SKE   =021
         BRU   IN2
         BRM   AIN
         STA*  IOEA
         BRR   ITEM
IN2      SKE   =031
         BRU   IN3
         BRM   IIN
         STA   ITMP
         LDA   IOREAL
         SKE   =0
         BRU   IN2R
         LDA   ITMP
         STA*  IOEA
         BRR   ITEM
IN2R     LTF   ITMP
         STD*  IOEA
         BRR   ITEM
IN3      BRM   RIN
         STD   VAL
         LDA   IOREAL
         SKE   =0
         BRU   IN3R
         LDP   VAL
         XST*  IOEA
         BRR   ITEM
IN3R     LDP   VAL
         STD*  IOEA
         BRR   ITEM
*
* GETFLD: FLDN characters of the record from INPOS into FLD: at most FW, fewer when a
* comma (consumed) or the end of the record comes first. A comma just after a full field
* is consumed as well, so `0,1.5` reads as two fields under (I1,F5.0) (our choice; RT63's
* rule for this case is not known).
GETFLD   DATA  0
         CLA
         STA   FLDN
GF1      LDA   FLDN
         SKE   FW
         BRU   GF1A
* a full field: a comma right after it is its separator and is consumed too
         LDA   INPOS
         SKG   BUFN
         BRU   *+2
         BRR   GETFLD
         SKE   BUFN
         BRU   *+2
         BRR   GETFLD
         LDX   INPOS
         LDA   BUF,2
         SKE   =073
         BRR   GETFLD
         MIN   INPOS
         BRR   GETFLD
GF1A     LDA   INPOS
         SKG   BUFN
         BRU   *+2
         BRR   GETFLD
         SKE   BUFN
         BRU   *+2
         BRR   GETFLD
         LDX   INPOS
         LDA   BUF,2
         MIN   INPOS
         SKE   =073
         BRU   GF2
         BRR   GETFLD
GF2      LDX   FLDN
         STA   FLD,2
         MIN   FLDN
         BRU   GF1
*
* ---- 223SYS: end of the list -----------------------------------------------------------
* The FORMAT up to the next data field (or its end): output emits its text, then the
* record; input fills its H and $ text from the record.
ENDLST   DATA  0
         BRM   FMTNXT
         LDA   IODIR
         SKE   =0
         BRU   EL1
         BRM   RECOUT
EL1      CLA
         STA   ERRSLT
         BRR   ENDLST
*
* ---- 233SYS: a whole array in the list: XFA/FFA a; XNA =n ---------------------------------
* The argument table holds the first element (+ the REAL flag) and the count's address.
ARRAY    DATA  0
         LDA   071
         STA   ARA
         LDA*  ARA
         STA   ARW
         ETR   =01000000
         SKE   =0
         LDA   =1
         STA   IOREAL
         LDA   ARW
         ETR   =037777
         STA   IOEA
         MIN   ARA
         LDA*  ARA
         STA   ARA
         LDA*  ARA
         STA   ARN
         LDA   071
         STA   015
AR1      LDA   ARN
         SKG   =0
         BRR   ARRAY
         SKR   ARN
         BRM   ITEM
         LDA   IOEA
         ADD   =1
         ADD   IOREAL
         STA   IOEA
         BRU   AR1
*
* ---- the record buffer ----------------------------------------------------------------------
* FMTOUT: A = a character for the output record (dropped beyond 132).
FMTOUT   DATA  0
         LDX   BUFN
         STA   FOCH
         CXA
         SKG   =131
         BRU   *+2
         BRR   FMTOUT
         LDA   FOCH
         STA   BUF,2
         MIN   BUFN
         BRR   FMTOUT
* FMTIN: A = the next character of the input record (060 past its end), INPOS + 1.
FMTIN    DATA  0
         LDA   INPOS
         SKG   BUFN
         BRU   *+2
         BRU   FI2
         SKE   BUFN
         BRU   FI1
FI2      MIN   INPOS
         LDA   =060
         BRR   FMTIN
FI1      LDX   INPOS
         LDA   BUF,2
         MIN   INPOS
         BRR   FMTIN
* FMTSKP: A = n characters of the input record skipped (X, H and $ on input).
FMTSKP   DATA  0
         ADD   INPOS
         STA   INPOS
         BRR   FMTSKP
* RECSEP: `/` or the end of the FORMAT with items left: the next record.
RECSEP   DATA  0
         LDA   IODIR
         SKE   =0
         BRU   RS1
         BRM   RECOUT
         BRR   RECSEP
RS1      BRM   RECIN
         BRR   RECSEP
*
* RECOUT: BUF(0..BUFN-1) to the device, then BUFN = 0.
RECOUT   DATA  0
         LDA   IODEV
         SKE   =0
         BRU   RO1
         LDA   =BUF
         LDB   BUFN
         BRM   TYPBUF
         BRU   RODONE
* the tape punch: 12 blank leader frames before the first record of the run (11 #5)
RO1      SKE   =3
         BRU   RO2
         LDA   LEADER
         SKE   =0
         BRU   RO1B
         LDA   =1
         STA   LEADER
         EOM   00044
         BRU   RO1C
RO1B     EOM   02044
RO1C     BRM   OUTBUF
         LDA   =052
         BRM   OUTCH
         TOPW
         BRM   WAITW
         BRU   RODONE
RO2      SKE   =5
         BRU   RO3
* the punch ready (CPT, SKS 014046); else ERR CARD, and RUN tries again
RO2P     SKS   014046
         BRU   RO2N
         BRM   PAD80
         LDA   =-12
         STA   ROROW
RO2A     EOM   02046
         BRM   OUTBUF
         TOPW
         BRM   WAITW
         MIN   ROROW
         SKN   ROROW
         BRU   RODONE
         BRU   RO2A
* the printer on line (SKS 012060); else ERR PRNT, and RUN tries again
RO3      SKS   012060
         BRU   RO3N
         LDA   BUF
         SKE   =1
         BRU   RO3A
         EOM   011460
         BRU   RO3C
RO3A     SKE   =0
         BRU   RO3C
         EOM   011660
RO3C     EOM   02060
         LDA   BUFN
         SKE   =0
         BRU   RO3D
         BRU   RO3E
RO3D     LDA   =060
         STA   BUF
         BRM   OUTBF1
RO3E     TOPW
         BRM   WAITW
         EOM   011660
RODONE   CLA
         STA   BUFN
         BRR   RECOUT
RO2N     BRM*  0265
         DATA  'CARD'
         BRU   RO2P
RO3N     BRM*  0265
         DATA  'PRNT'
         BRU   RO3
ROROW    DATA  0
LEADER   DATA  0
*
* OUTBUF: BUF(0..BUFN-1) on the connected output unit; OUTBF1 from column 2 (printer).
OUTBUF   DATA  0
         CLA
         STA   OBI
         LDA   OUTBUF
         STA   OUTBF1
         BRU   OB1
OUTBF1   DATA  0
         LDA   =1
         STA   OBI
OB1      LDA   OBI
         SKE   BUFN
         BRU   OB2
         BRR   OUTBF1
OB2      LDX   OBI
         LDA   BUF,2
         ETR   =077
         BRM   OUTCH
         MIN   OBI
         BRU   OB1
OBI      DATA  0
* OUTCH: A = one character into W (bits 0-5).
OUTCH    DATA  0
         CLB
         LSH   18
         STA   OCW
         MIW   OCW
         BRR   OUTCH
OCW      DATA  0
WAITW    DATA  0
WW1      BRTW
         BRU   WW1
         BRR   WAITW
* PAD80: a card record is always 80 columns (060 blanks).
PAD80    DATA  0
PD1      LDA   BUFN
         SKG   =79
         BRU   *+2
         BRR   PAD80
         LDA   =060
         BRM   FMTOUT
         BRU   PD1
*
* RECIN: the next record into BUF, BUFN = its length (CR not stored), INPOS = 0.
RECIN    DATA  0
         CLA
         STA   BUFN
         STA   INPOS
         LDA   IODEV
         SKE   =4
         BRU   RI1
RI0      SKS   012006
         BRU   RINOC
         EOM   02006
         LDA   =-80
         STA   RICNT
RI0A     WIM   RIW
         LDA   RIW
         ETR   =077
         BRM   FMTOUT
         MIN   RICNT
         SKN   RICNT
         BRU   RI0B
         BRU   RI0A
* one more WIM takes the zero word the channel makes of the end of the card
RI0B     WIM   RIW
         BRM   WAITW
         BRR   RECIN
RINOC    BRM*  0265
         DATA  'LCRD'
         BRU   RI0
RI1      SKE   =1
         BRU   RI2
         EOM   02001
         BRU   RI3
RI2      EOM   02004
RI3      WIM   RIW
         LDA   RIW
         ETR   =077
         SKE   =052
         BRU   RI4
         DSC
         BRR   RECIN
RI4      BRM   FMTOUT
         BRU   RI3
RICNT    DATA  0
RIW      DATA  0
*
IODIR    DATA  0
IODEV    DATA  0
IOLINK   DATA  0
IOT      DATA  0
IOEOR    DATA  0
IOMARK   DATA  0
IOSAVX   DATA  0
IOEA     DATA  0
IOREAL   DATA  0
ICODE    DATA  0
ITMP     DATA  0
VAL      BSS   2
ARA      DATA  0
ARW      DATA  0
ARN      DATA  0
FOCH     DATA  0
FLDN     DATA  0
FLD      BSS   132
BUFN     DATA  0
INPOS    DATA  0
BUF      BSS   133
*
RELEND   EQU   *
* ---- transfer-vector and POP-vector words ---------------------------------------------------
         AORG  0207
         BRU   ACCEPT
         BRU   ACCTAP
         BRU   PRINT
         BRU   PUNCH
         BRU   PUNTAP
         BRU   TYPE
         AORG  0216
         BRU   READ
         AORG  0223
         BRU   ENDLST
         AORG  0233
         BRU   ARRAY
         AORG  0120
         BRU   XIOP
         BRU   FIOP
* back to the relocatable section, so that the literal pool follows the code
         ORG   RELEND
         END
