C     ARITH IF: one feature, prints  name => value
      I = -4
      IF (I) 20,30,40
   20 J = 1
      GO TO 50
   30 J = 2
      GO TO 50
   40 J = 3
   50 TYPE 10, J
   10 FORMAT($ARITHIF => $I5)
      STOP
      END
