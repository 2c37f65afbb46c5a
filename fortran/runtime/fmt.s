* fmt.s -- the run-time FORMAT scanner (235SYS; fortran2.md 3.5)
*
* Worked example: FORMAT (I3,2F12.6,$ DONE$) is stored by the compiler as the BCD text
* `[I3,2F12.6,$ DONE$]` behind a BRU. FMTBEG with FBASE = its first word checks the `[`;
* then each FMTNXT returns the next data field: A = 031 (I), FW = 3; A = 026 (F), FW = 12,
* FD = 6, twice (the repeat count); a third call types nothing for the item but emits the
* text ` DONE` into the record through FMTOUT and returns A = 0 at the closing `]`.
*
* Codes: F E I A with w and .d, nX, nH, $text$, /, nP and -nP, repeat counts on fields
* and on groups (two levels of parentheses inside the outer pair), commas, + and blanks
* ignored; anything else, or w > 132 or d > 60, types ERR FCHR and halts. At the end of the FORMAT the caller
* ends the record and calls FMTRES, which restarts at the last outer-level group (with
* its repeat count) or, without one, at the beginning -- the FORTRAN II rule.
* Input: X skips characters of the record (FMTSKP); H and $ fields take theirs.
*
* On input, H and $ text is replaced by the record's characters (RT63 DLRIN), so a
* FORMAT read by ACCEPT types the operator's text when it is used for output.
*
* Known inaccuracies: the scale factor nP (FSCALE) is applied by F output
* only (conv.s).
         IDENT FMT
         DEF   FMTBEG,FMTNXT,FMTRES,FBASE,FW,FD,FSCALE,FANY
         REF   FMTOUT,FMTSKP,FMTIN,IODIR,RECSEP
*
* FMTBEG: FBASE = address of the first text word. Checks the opening `[`.
FMTBEG   DATA  0
         CLA
         STA   FPOS
         STA   FLEV
         STA   RCNT
         STA   FSCALE
         STA   FANY
         LDA   =1
         STA   RSPOS
         STA   RSCNT
         BRM   GETFC
         SKE   =035
         BRU   FBAD
         BRR   FMTBEG
*
* FMTRES: restart after the end of the FORMAT was reached with items left.
FMTRES   DATA  0
         LDA   FANY
         SKE   =0
         BRU   FR1
         BRM*  0265
         DATA  'EIOL'
         HLT
FR1      LDA   RSPOS
         STA   FPOS
         CLA
         STA   FLEV
         STA   RCNT
         LDA   RSPOS
         SKE   =1
         BRU   *+2
         BRR   FMTRES
         LDA   =1
         STA   FLEV
         LDA   RSPOS
         STA   G1POS
         LDA   RSCNT
         STA   G1CNT
         BRR   FMTRES
*
* FMTNXT: next data field. A = its code (021 A, 025 E, 026 F, 031 I), FW/FD set; A = 0 at
* the closing `]` of the FORMAT.
FMTNXT   DATA  0
         LDA   RCNT
         SKE   =0
         BRU   FN0
         BRU   FNLOOP
FN0      SKR   RCNT
         LDA   FCODE
         BRR   FMTNXT
FNLOOP   CLA
         STA   NUM
         STA   HAVEN
         STA   NEGN
FNL1     BRM   GETFC
         SKE   =073
         BRU   *+2
         BRU   FNLOOP
         SKE   =020
         BRU   *+2
         BRU   FNLOOP
         SKE   =060
         BRU   *+2
         BRU   FNL1
         SKE   =012
         BRU   *+2
         BRU   FNL1
         SKE   =040
         BRU   FNL2
         LDA   =1
         STA   NEGN
         BRU   FNL1
FNL2     STA   CH
         SKG   =011
         BRU   FNDIG
         BRU   FNCODE
FNDIG    BRM   UNGET
         BRM   GETNUM
         STA   NUM
         LDA   =1
         STA   HAVEN
         BRU   FNL1
FNCODE   SKE   =061
         BRU   FNC1
         BRM   RECSEP
         BRU   FNLOOP
FNC1     SKE   =035
         BRU   FNC2
         BRM   DEFN
         LDA   FLEV
         SKE   =0
         BRU   FNC1B
         LDA   =1
         STA   FLEV
         LDA   FPOS
         STA   G1POS
         STA   RSPOS
         LDA   NUM
         STA   G1CNT
         STA   RSCNT
         BRU   FNLOOP
FNC1B    SKE   =1
         BRU   FBAD
         LDA   =2
         STA   FLEV
         LDA   FPOS
         STA   G2POS
         LDA   NUM
         STA   G2CNT
         BRU   FNLOOP
FNC2     SKE   =055
         BRU   FNC3
         LDA   FLEV
         SKE   =0
         BRU   FNC2A
         CLA
         BRR   FMTNXT
FNC2A    SKE   =1
         BRU   FNC2B
         SKR   G1CNT
         LDA   G1CNT
         SKE   =0
         BRU   FNC2C
         CLA
         STA   FLEV
         BRU   FNLOOP
FNC2C    LDA   G1POS
         STA   FPOS
         BRU   FNLOOP
FNC2B    SKR   G2CNT
         LDA   G2CNT
         SKE   =0
         BRU   FNC2D
         LDA   =1
         STA   FLEV
         BRU   FNLOOP
FNC2D    LDA   G2POS
         STA   FPOS
         BRU   FNLOOP
FNC3     SKE   =053
         BRU   FNC4
FNC3A    BRM   GETFC
         SKE   =053
         BRU   *+2
         BRU   FNLOOP
         STA   CH
         LDA   IODIR
         SKE   =0
         BRU   FNC3B
         LDA   CH
         BRM   FMTOUT
         BRU   FNC3A
FNC3B    BRM   FMTIN
         BRM   PUTFC
         BRU   FNC3A
FNC4     SKE   =030
         BRU   FNC5
         BRM   DEFN
FNC4A    LDA   NUM
         SKE   =0
         BRU   *+2
         BRU   FNLOOP
         SKR   NUM
         BRM   GETFC
         STA   CH
         LDA   IODIR
         SKE   =0
         BRU   FNC4B
         LDA   CH
         BRM   FMTOUT
         BRU   FNC4A
FNC4B    BRM   FMTIN
         BRM   PUTFC
         BRU   FNC4A
FNC5     SKE   =067
         BRU   FNC6
         BRM   DEFN
         LDA   IODIR
         SKE   =0
         BRU   FNC5B
FNC5A    LDA   NUM
         SKE   =0
         BRU   *+2
         BRU   FNLOOP
         SKR   NUM
         LDA   =060
         BRM   FMTOUT
         BRU   FNC5A
FNC5B    LDA   NUM
         BRM   FMTSKP
         BRU   FNLOOP
FNC6     SKE   =047
         BRU   FNC7
         LDA   NEGN
         SKE   =0
         BRU   FNC6A
         LDA   NUM
         BRU   FNC6B
FNC6A    LDA   NUM
         CNA
FNC6B    STA   FSCALE
         BRU   FNLOOP
FNC7     SKE   =026
         BRU   *+2
         BRU   FNFLD
         SKE   =025
         BRU   *+2
         BRU   FNFLD
         SKE   =031
         BRU   *+2
         BRU   FNFLD
         SKE   =021
         BRU   FBAD
FNFLD    STA   FCODE
         BRM   DEFN
         LDA   NUM
         SUB   =1
         STA   RCNT
         BRM   GETNUM
         STA   FW
         CLA
         STA   FD
         BRM   GETFC
         SKE   =033
         BRU   FNF1
         BRM   GETNUM
         STA   FD
         BRU   FNF2
FNF1     BRM   UNGET
* w beyond a record or d beyond 60 digits: a bad FORMAT (the conversions' buffers)
FNF2     LDA   FW
         SKG   =132
         BRU   *+2
         BRU   FBAD
         LDA   FD
         SKG   =60
         BRU   *+2
         BRU   FBAD
         LDA   =1
         STA   FANY
         LDA   FCODE
         BRR   FMTNXT
*
* DEFN: a missing repeat count is 1.
DEFN     DATA  0
         LDA   HAVEN
         SKE   =0
         BRR   DEFN
         LDA   =1
         STA   NUM
         BRR   DEFN
*
FBAD     BRM*  0265
         DATA  'FCHR'
         HLT
         BRU   FBAD
*
* GETNUM: the decimal number at FPOS (0 if none), A = its value.
GETNUM   DATA  0
         CLA
         STA   GNV
GN1      BRM   GETFC
         SKG   =011
         BRU   GN2
         BRM   UNGET
         LDA   GNV
         BRR   GETNUM
GN2      STA   GND
         LDA   GNV
         ADD   GNV
         STA   GNV
         ADD   GNV
         ADD   GNV
         ADD   GNV
         ADD   GNV
         ADD   GND
         STA   GNV
         BRU   GN1
GNV      DATA  0
GND      DATA  0
*
* GETFC: A = the FORMAT character at FPOS (4 a word, first in bits 0-5), FPOS + 1.
GETFC    DATA  0
         LDA   FPOS
         RSH   2
         ADD   FBASE
         STA   GFA
         LDA   FPOS
         ETR   =3
         STA   GFK
         MIN   FPOS
         LDA*  GFA
         STA   GFW
GF1      LDA   GFK
         SKE   =3
         BRU   GF2
         LDA   GFW
         ETR   =077
         BRR   GETFC
GF2      LDA   GFW
         RSH   6
         STA   GFW
         MIN   GFK
         BRU   GF1
* PUTFC: A = a character stored over the FORMAT character just read (at FPOS - 1): H and
* $ fields on input take their text from the record, so a later output shows it.
PUTFC    DATA  0
         STA   PFC
         LDA   FPOS
         SUB   =1
         STA   PFP
         RSH   2
         ADD   FBASE
         STA   GFA
         LDA   PFP
         ETR   =3
         STA   GFK
         LDA   =077
         STA   PFM
PF1      LDA   GFK
         SKE   =3
         BRU   PF2
         LDA   PFM
         EOR   =077777777
         ETR*  GFA
         MRG   PFC
         STA*  GFA
         BRR   PUTFC
PF2      LDA   PFM
         CLB
         LSH   6
         STA   PFM
         LDA   PFC
         CLB
         LSH   6
         STA   PFC
         MIN   GFK
         BRU   PF1
PFC      DATA  0
PFP      DATA  0
PFM      DATA  0
UNGET    DATA  0
         LDA   FPOS
         SUB   =1
         STA   FPOS
         BRR   UNGET
GFA      DATA  0
GFK      DATA  0
GFW      DATA  0
*
FBASE    DATA  0
FPOS     DATA  0
FLEV     DATA  0
G1POS    DATA  0
G1CNT    DATA  0
G2POS    DATA  0
G2CNT    DATA  0
RSPOS    DATA  0
RSCNT    DATA  0
RCNT     DATA  0
FCODE    DATA  0
FW       DATA  0
FD       DATA  0
FSCALE   DATA  0
FANY     DATA  0
NUM      DATA  0
HAVEN    DATA  0
NEGN     DATA  0
CH       DATA  0
         END
