C     COMPUTED GOTO: one feature, prints  name => value
      I = 2
      GO TO (20,30,40), I
   20 J = 20
      GO TO 50
   30 J = 30
      GO TO 50
   40 J = 40
   50 TYPE 10, J
   10 FORMAT($CGOTO => $I5)
      STOP
      END
