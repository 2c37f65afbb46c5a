C     ASSIGN INT: one feature, prints  name => value
      I = 7
      TYPE 10, I
   10 FORMAT($ASSIGN => $I5)
      STOP
      END
