* DACON -- the lab's digital-to-analog output routine (SYMBOL), on docs/DA-
* CONVERTER.md.
*
* Worked example (memo App. D, block 2, output mode 1):
*     CALL DACON(4,5,6,SC(K3),SC(K4),SC(K5))
* sends three values to the memory oscilloscope: for each pair, EOM 01007n
* alerts D-A channel n and POT sends FIX(v*2**23), so SC = 0.5 gives the word
* 020000000 (+5 V). With n channels DACON takes 2n arguments: n INTEGER
* channel numbers, then n REAL values (the memo calls it with n = 2, 3, 4, 5).
* Channel 7 is the plotter pen (unit 077 of the D-A interface): a value >= 0.5
* lowers the pen (EOM 014077), a smaller one raises it (EOM 012077); this is
* how the FORTRAN subprograms PENUP and PENDOWN reach the pen. DACON does not
* wait for the pen: PENUP and PENDOWN count out its 25 ms themselves (a FORTRAN
* subprogram's only way to wait, and what their 22 words in the memo's map
* hold; listings/NOTES.md P3). Values outside -1..+1 are clipped to the
* converter's limits (-1 and +1-2**-23).
*
* Arguments come through the run-time's argument table (fortran2.md 5.3): the
* number of actuals is (write pointer 015) - (table base 071), one table word
* each; every actual is then fetched with XSD/FSD, which type-checks it (ERR
* ARGM), and BRM* 0202 checks that all were consumed. A bad count or channel
* types ERR DANA / ERR DACH through the run-time's message typer (BRM 0401)
* and returns without output.
*
* Known inaccuracies: no listing of the lab's DACON survives; the memo's map
* gives it 67 words, this one is 107 (with its literals). The channel-7 pen is
* this project's reading (the memo's channels skip 3, but nothing says what
* drove the pen). Counters are kept in memory, not in X, because the POP
* handlers may use X.
*
         IDENT DACON
         DEF   DACON
XSD      POPD  0100
FSD      POPD  0101
XST      POPD  0104
LDP      POPD  0125
FLM      POPD  0141
*
DACON    DATA  0                 return link
         BRM*  0201              argument read pointer 016 <- 071
         LDA   015               number of actual arguments
         SUB   071
         SKA   =1                it must be even
         BRU   BADN
         RSH   1                 n = channels = values
         SKG   =0
         BRU   BADN
         SKG   =7
         BRU   NOK
         BRU   BADN
NOK      CNA                     K counts from -n up to 0
         STA   MINUSN
         STA   K
* the n channel numbers, into CHAN+7-n ... CHAN+6
CHLOOP   XSD   CHS
         LDX   K
         LDA*  CHS
         SKG   =0
         BRU   BADC
         SKG   =7
         BRU   CHOK
         BRU   BADC
CHOK     STA   CHAN+7,2
         MIN   K
         LDA   K
         SKG   =-1
         BRU   CHLOOP
* the n values, each converted and sent to its channel
         LDA   MINUSN
         STA   K
VLOOP    FSD   VS
         LDP*  VS
         STA   HIW
         STB   LOW
         LDA   LOW               exponent field, bits 15-23 of the low word
         ETR   =0777
         SKG   =0
         BRU   INRANGE           exponent 0
         SKG   =0377
         BRU   CLIP              exponent 1..255: ABS(v) >= 1
INRANGE  LDA   HIW
         LDB   LOW
         FLM   TWO23             v*2**23, a fraction with the point after bit 0
         XST   WORD
         BRU   SEND
CLIP     LDA   =037777777        +1-2**-23
         SKN   HIW
         BRU   *+2
         LDA   =040000000        -1
         STA   WORD
SEND     LDX   K
         LDA   CHAN+7,2
         SKG   =6
         BRU   DAOUT
         LDA   WORD              channel 7: the pen
         SKG   =017777777
         BRU   PENU
         EOM   014077            pen down
         BRU   NEXTV
PENU     EOM   012077            pen up
         BRU   NEXTV
DAOUT    ADD   EOMCH             EOM 01007n for channel n
         STA   EOMW
         EXU   EOMW
         POT   WORD
NEXTV    MIN   K
         LDA   K
         SKG   =-1
         BRU   VLOOP
         BRM*  0202              all 2n arguments consumed
         BRR   DACON
*
BADN     BRM   0401              ERR DANA: odd or impossible number of arguments
         DATA  'DANA'
         BRR   DACON
BADC     BRM   0401              ERR DACH: channel not 1..7
         DATA  'DACH'
         BRR   DACON
*
EOMCH    EOM   010070            template: + n = EOM 01007n
EOMW     DATA  0
TWO23    DATA  030,020000000     2.0**23, low word (exponent) first
MINUSN   DATA  0
K        DATA  0
WORD     DATA  0
HIW      DATA  0
LOW      DATA  0
CHS      BSS   2                 dummy slots
VS       BSS   2
CHAN     BSS   7                 channel numbers, CHAN+7-n .. CHAN+6
         END
