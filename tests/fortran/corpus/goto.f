C     GOTO: one feature, prints  name => value
      I = 1
      GO TO 20
      I = 2
   20 TYPE 10, I
   10 FORMAT($GOTO => $I5)
      STOP
      END
