C     STMT FUNCTION: one feature, prints  name => value
      F(Q) = Q*Q + 1.
      X = F(3.)
      TYPE 10, X
   10 FORMAT($STMTFN => $F10.4)
      STOP
      END
