* twice.s: A := 2*A; called by BRM, returns through its first word.
         IDENT TWICE
         DEF   TWICE
TWICE    DATA  0
         LSH   1
         BRR   TWICE
         END
