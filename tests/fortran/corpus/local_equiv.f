C     LOCAL EQUIV: one feature, prints  name => value
      DIMENSION A(3)
      EQUIVALENCE (A(2),Y)
      Y = 6.5
      TYPE 10, A(2)
   10 FORMAT($LEQUIV => $F10.4)
      STOP
      END
