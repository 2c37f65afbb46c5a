C     SENSE SWITCH: one feature, prints  name => value
      J = 0
      IF (SENSE SWITCH 1) 20,30
   20 J = 1
   30 TYPE 10, J
   10 FORMAT($SSWITCH => $I5)
      STOP
      END
