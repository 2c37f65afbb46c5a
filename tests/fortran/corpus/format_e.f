C     FORMAT E: one feature, prints  name => value
      X = 1234.5
      TYPE 10, X
   10 FORMAT($EFMT => $E12.4)
      STOP
      END
