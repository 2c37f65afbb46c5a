* demo.s: doubles N by calling TWICE (twice.s), stores the result, halts.
         IDENT DEMO
         REF   TWICE
START    LDA   N
         BRM   TWICE
         STA   RESULT
         HLT
N        DATA  21
RESULT   BSS   1
         END   START
