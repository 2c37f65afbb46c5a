C     SENSE LIGHT: one feature, prints  name => value
      SENSE LIGHT 0
      SENSE LIGHT 3
      J = 0
      IF (SENSE LIGHT 3) 20,30
   20 J = J + 1
   30 IF (SENSE LIGHT 3) 40,50
   40 J = J + 10
   50 TYPE 10, J
   10 FORMAT($SLIGHT => $I5)
      STOP
      END
