C     IMPLIED DO: one feature, prints  name => value
      DIMENSION K(4)
      DO 20 I = 1, 4
   20 K(I) = 10*I
      TYPE 10, (K(I), I = 1, 4)
   10 FORMAT($IMPDO => $4I5)
      STOP
      END
