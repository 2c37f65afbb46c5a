C     INT PRECEDENCE: one feature, prints  name => value
      I = 2 + 3*4 - 6/2
      TYPE 10, I
   10 FORMAT($PRECED => $I5)
      STOP
      END
