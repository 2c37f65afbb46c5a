C     BLANKS IGNORED: one feature, prints  name => value
      I J K = 1 2
      TYPE 10, IJK
   10 FORMAT($BLANKS => $I5)
      STOP
      END
